"""The shipped synthetic scenarios and roads: each module writes its maps/ folder
(`coopdrive make-scenario <name>`)."""
