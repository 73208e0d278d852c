<nodes>
    <node id="N0" x="0.0" y="0.0" type="priority"/>
    <node id="N1" x="1400.0" y="0.0" type="priority"/>
    <node id="N2" x="2400.0" y="0.0" type="priority"/>
</nodes>
