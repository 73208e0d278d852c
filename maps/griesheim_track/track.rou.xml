<?xml version="1.0" encoding="UTF-8"?>
<!-- No other traffic on the test track: the AV, av1, comes from scenario.yaml. -->
<routes/>
