<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane i of "in" continues on lane i of "out": both edges lay their lanes around the
     same edge line (spreadType center), so out_0 lies 1.6 m right of in_0 and out_1 1.6 m
     right of in_1, and both internal lanes shift 1.6 m to the right across J. -->
<connections>
    <connection from="in" to="out" fromLane="0" toLane="0"/>
    <connection from="in" to="out" fromLane="1" toLane="1"/>
</connections>
