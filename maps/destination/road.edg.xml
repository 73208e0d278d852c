<edges>
    <edge id="E0" from="N0" to="N1" numLanes="2" speed="13.89"/>
    <edge id="E1" from="N1" to="N2" numLanes="2" speed="13.89"/>
</edges>
