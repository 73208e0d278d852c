<edges>
    <edge id="a" from="W" to="J1" numLanes="2" speed="13.89"/>
    <edge id="b" from="J1" to="J2" numLanes="2" speed="13.89"/>
    <edge id="c" from="J2" to="J3" numLanes="2" speed="13.89"/>
    <edge id="d" from="J3" to="E" numLanes="2" speed="13.89"/>
    <edge id="s1in" from="N1" to="J1" numLanes="1" speed="13.89"/>
    <edge id="s1out" from="J1" to="S1" numLanes="1" speed="13.89"/>
    <edge id="s2in" from="N2" to="J2" numLanes="1" speed="13.89"/>
    <edge id="s2out" from="J2" to="S2" numLanes="1" speed="13.89"/>
    <edge id="s3out" from="J3" to="S3" numLanes="1" speed="13.89"/>
</edges>
