<edges>
  <edge id="main_in" from="W" to="J" numLanes="1" speed="13.89" priority="3"/>
  <edge id="main_out" from="J" to="E" numLanes="1" speed="13.89" priority="3"/>
  <edge id="side_in" from="S" to="J" numLanes="1" speed="13.89" priority="1"/>
</edges>
