"""SUMO's side of the tools: outputs redirected into the run folder (outputs), SUMO's own
driver on the AVs' routes (baseline), the red-light judge from SUMO's own records (red)."""
