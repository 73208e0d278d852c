<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/lane_add_junction: no background traffic; the two AVs come from scenario.yaml. -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" decel="4.5" sigma="0.5"/>
</routes>
