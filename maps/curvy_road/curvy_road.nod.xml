<nodes>
  <node id="n0" x="0.000" y="0.000" type="priority"/>
  <node id="n1" x="350.000" y="300.000" type="priority"/>
  <node id="n2" x="530.000" y="380.000" type="priority"/>
  <node id="n3" x="464.641" y="613.205" type="priority"/>
</nodes>
