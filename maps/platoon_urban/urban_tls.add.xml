<additional>
    <tlLogic id="J1" type="static" programID="platoon" offset="0">
        <phase duration="60" state="rrGGG"/>
        <phase duration="3" state="rryyy"/>
        <phase duration="24" state="GGrrr"/>
        <phase duration="3" state="yyrrr"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="platoon" offset="40">
        <phase duration="60" state="rrGGG"/>
        <phase duration="3" state="rryyy"/>
        <phase duration="24" state="GGrrr"/>
        <phase duration="3" state="yyrrr"/>
    </tlLogic>
</additional>
