<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/lane_add_junction: a straight 2-lane road that becomes 3 lanes at J (a priority
     junction, no signal); both lanes keep their index, so the internal
     lanes run diagonally across J (issue 19). netconvert: see README.md. -->
<nodes>
    <node id="W" x="0.0" y="0.0" type="dead_end"/>
    <node id="J" x="250.0" y="0.0" type="priority" radius="4.0"/>
    <node id="E" x="500.0" y="0.0" type="dead_end"/>
</nodes>
