<nodes>
  <node id="W" x="0" y="0"/>
  <node id="J1" x="250" y="0" type="priority"/>
  <node id="J2" x="500" y="0" type="priority"/>
  <node id="E" x="850" y="0"/>
</nodes>
