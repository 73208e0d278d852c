<edges>
    <edge id="e1" from="N0" to="N1" numLanes="2" speed="14.00"/>
    <edge id="e2" from="N1" to="N2" numLanes="2" speed="8.00"/>
</edges>
