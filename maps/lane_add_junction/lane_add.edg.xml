<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="in" from="W" to="J" numLanes="2" speed="13.89" priority="2" spreadType="center"/>
    <edge id="out" from="J" to="E" numLanes="3" speed="13.89" priority="2" spreadType="center"/>
</edges>
