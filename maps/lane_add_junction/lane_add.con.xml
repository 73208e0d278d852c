<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane i of "in" continues on lane i of "out": "out" has its lanes laid to the right of
     the same edge line as "in", so its lane 0 lies 3.2 m right of in_0 and lane 1 3.2 m
     right of in_1, and both internal lanes shift 3.2 m to the right across J. -->
<connections>
    <connection from="in" to="out" fromLane="0" toLane="0"/>
    <connection from="in" to="out" fromLane="1" toLane="1"/>
</connections>
