<nodes>
    <node id="N0" x="0.0" y="0.0" type="priority"/>
    <node id="N1" x="1600.0" y="0.0" type="priority"/>
</nodes>
