<nodes>
  <node id="W" x="0" y="0"/>
  <node id="J" x="400" y="0" type="priority"/>
  <node id="E" x="800" y="0"/>
  <node id="S" x="400" y="-300"/>
</nodes>
