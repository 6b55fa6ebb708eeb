<?xml version="1.0" encoding="UTF-8"?>
<!-- a 200 m square loop, one lane each way (two-way streets); junction b has a traffic light whose program is
     signal_square.tll.xml (red for the loop's direction during the first 30 s) -->
<nodes>
    <node id="a" x="0" y="0" type="priority" radius="12"/>
    <node id="b" x="200" y="0" type="traffic_light" tl="tb" radius="12"/>
    <node id="c" x="200" y="200" type="priority" radius="12"/>
    <node id="d" x="0" y="200" type="priority" radius="12"/>
</nodes>
