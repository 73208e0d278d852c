<nodes>
  <node id="W" x="0.0" y="0.0" type="priority"/>
  <node id="J" x="850.0" y="0.0" type="traffic_light" tl="J"/>
  <node id="E" x="1000.0" y="0.0" type="priority"/>
</nodes>
