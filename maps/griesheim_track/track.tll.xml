<tlLogics>
  <!-- A mobile traffic light on the straight track: green 0-40 s, amber 40-43 s, red 43-75 s, green again at 75 s. -->
  <tlLogic id="J" type="static" programID="0" offset="0">
    <phase duration="40" state="G"/>
    <phase duration="3" state="y"/>
    <phase duration="32" state="r"/>
  </tlLogic>
</tlLogics>
