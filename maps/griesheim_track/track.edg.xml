<edges>
  <edge id="in" from="W" to="J" numLanes="1" speed="13.89"/>
  <edge id="out" from="J" to="E" numLanes="1" speed="13.89"/>
</edges>
