<connections>
  <connection from="a" to="b" fromLane="0" toLane="0"/>
  <connection from="a" to="b" fromLane="0" toLane="1"/>
  <connection from="b" to="c" fromLane="0" toLane="0"/>
  <connection from="b" to="c" fromLane="1" toLane="0"/>
</connections>
