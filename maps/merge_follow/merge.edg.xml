<edges>
  <edge id="a" from="W" to="J1" numLanes="1" speed="13.89"/>
  <edge id="b" from="J1" to="J2" numLanes="2" speed="13.89">
    <lane index="0" disallow="delivery"/>
  </edge>
  <edge id="c" from="J2" to="E" numLanes="1" speed="13.89"/>
</edges>
