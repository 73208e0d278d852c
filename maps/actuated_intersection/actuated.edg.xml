<edges>
  <edge id="in_W" from="W" to="J1" numLanes="2" speed="13.89"/>
  <edge id="out_W" from="J1" to="W" numLanes="2" speed="13.89"/>
  <edge id="in_E" from="E" to="J1" numLanes="2" speed="13.89"/>
  <edge id="out_E" from="J1" to="E" numLanes="2" speed="13.89"/>
  <edge id="in_S" from="S" to="J1" numLanes="2" speed="13.89"/>
  <edge id="out_S" from="J1" to="S" numLanes="2" speed="13.89"/>
  <edge id="in_N" from="N" to="J1" numLanes="2" speed="13.89"/>
  <edge id="out_N" from="J1" to="N" numLanes="2" speed="13.89"/>
</edges>
