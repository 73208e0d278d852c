<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/platoon_string: no background traffic. -->
<routes>
</routes>
