<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>DeviceListPage</name>
    <message numerus="yes">
        <source>%n serial port(s) that may be a robot board.</source>
        <translation>
            <numerusform>%n serial port that may be a robot board.</numerusform>
            <numerusform>%n serial ports that may be a robot board.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB device(s) found, %1 of them known to headscan. %2</source>
        <translation>
            <numerusform>%n USB device found, %1 of them known to headscan. %2</numerusform>
            <numerusform>%n USB devices found, %1 of them known to headscan. %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>HausdorffAlignPage</name>
    <message numerus="yes">
        <source>ICP: %n iteration</source>
        <translation>
            <numerusform>ICP: %n iteration</numerusform>
            <numerusform>ICP: %n iteration</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>ICP: %n iterations</source>
        <translation>
            <numerusform>ICP: %n iterations</numerusform>
            <numerusform>ICP: %n iterations</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>HausdorffResultPage</name>
    <message numerus="yes">
        <source>%n sample beyond the colour range (the last bar).</source>
        <translation>
            <numerusform>%n sample beyond the colour range (the last bar).</numerusform>
            <numerusform>%n sample beyond the colour range (the last bar).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples beyond the colour range (the last bar).</source>
        <translation>
            <numerusform>%n samples beyond the colour range (the last bar).</numerusform>
            <numerusform>%n samples beyond the colour range (the last bar).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>HeadCropEditPage</name>
    <message numerus="yes">
        <source>%n piece</source>
        <translation>
            <numerusform>%n piece</numerusform>
            <numerusform>%n piece</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n pieces</source>
        <translation>
            <numerusform>%n pieces</numerusform>
            <numerusform>%n pieces</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>HistogramWidget</name>
    <message numerus="yes">
        <source>%n sample beyond %1 (the last bar)</source>
        <translation>
            <numerusform>%n sample beyond %1 (the last bar)</numerusform>
            <numerusform>%n sample beyond %1 (the last bar)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples beyond %1 (the last bar)</source>
        <translation>
            <numerusform>%n samples beyond %1 (the last bar)</numerusform>
            <numerusform>%n samples beyond %1 (the last bar)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LiveScanRunPage</name>
    <message numerus="yes">
        <source>Done: %n frame(s) fused, mesh of %1 triangles. Finish adds it to the document.</source>
        <translation>
            <numerusform>Done: %n frame fused, mesh of %1 triangles. Finish adds it to the document.</numerusform>
            <numerusform>Done: %n frames fused, mesh of %1 triangles. Finish adds it to the document.</numerusform>
        </translation>
    </message>
</context>
</TS>
