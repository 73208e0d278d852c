<nodes>
  <node id="J1" x="0" y="0" type="traffic_light"/>
  <node id="W" x="-520.0" y="0.0" type="priority"/>
  <node id="E" x="480.0" y="0.0" type="priority"/>
  <node id="S" x="0.0" y="-450.0" type="priority"/>
  <node id="N" x="0.0" y="450.0" type="priority"/>
</nodes>
