<edges>
    <edge id="E0" from="N0" to="N1" numLanes="2" speed="13.89"/>
</edges>
