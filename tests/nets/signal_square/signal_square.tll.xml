<?xml version="1.0" encoding="UTF-8"?>
<!-- the program of junction b: the loop's link (ab -> bc, index 1 with netconvert's options of cosim.tracks)
     red for 30 s, green for 27 s, amber for 3 s; the other link (cb -> ba) always green -->
<tlLogics>
    <tlLogic id="tb" type="static" programID="square" offset="0">
        <phase duration="30" state="Gr"/>
        <phase duration="27" state="GG"/>
        <phase duration="3" state="Gy"/>
    </tlLogic>
</tlLogics>
