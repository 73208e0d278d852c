<edges>
    <edge id="e1" from="N0" to="N1" numLanes="1" speed="14.00"/>
</edges>
