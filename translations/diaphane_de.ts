<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Diagnostic</name>
    <message>
        <location filename="../ui/DiagnosticText.cpp" line="12"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CasePanel</name>
    <message>
        <location filename="../ui/CasePanel.cpp" line="23"/>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="23"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="27"/>
        <source>Filter segments</source>
        <translation>Segmente filtern</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="31"/>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="31"/>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="56"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="57"/>
        <source>Patient ID</source>
        <translation>Patienten-ID</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="58"/>
        <source>Study</source>
        <translation>Studie</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="59"/>
        <source>Study date</source>
        <translation>Studiendatum</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="60"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="61"/>
        <source>Modality</source>
        <translation>Modalität</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="62"/>
        <source>Manufacturer</source>
        <translation>Hersteller</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="63"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="66"/>
        <source>Dimensions</source>
        <translation>Abmessungen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="67"/>
        <source>Spacing (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::MainWindow</name>
    <message>
        <location filename="../ui/MainWindow.cpp" line="29"/>
        <location filename="../ui/MainWindow.cpp" line="219"/>
        <source>Diaphane</source>
        <translation>Diaphane</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="51"/>
        <source>Case</source>
        <translation>Fall</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="43"/>
        <source>No case open</source>
        <translation>Kein Fall geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="59"/>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="63"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="67"/>
        <source>Opened</source>
        <translation>Geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="95"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="95"/>
        <source>The case has changes that are not saved. Save them first?</source>
        <translation>Der Fall hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="112"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="113"/>
        <source>&amp;Open files...</source>
        <translation>Dateien ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="114"/>
        <source>Open &amp;DICOM folder...</source>
        <translation>&amp;DICOM-Ordner öffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="115"/>
        <source>Save case &amp;as...</source>
        <translation>Fall speichern &amp;unter...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="117"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="118"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="119"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="122"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="129"/>
        <source>Open case, volume, meshes or segmentation</source>
        <translation>Fall, Volumen, Netze oder Segmentierung öffnen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="130"/>
        <source>Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;All files (*)</source>
        <translation>Unterstützte Dateien (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="136"/>
        <source>Open DICOM folder</source>
        <translation>DICOM-Ordner öffnen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="142"/>
        <source>Save case</source>
        <translation>Fall speichern</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="143"/>
        <source>Diaphane case (*.diaphane.json)</source>
        <translation>Diaphane-Fall (*.diaphane.json)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="148"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="150"/>
        <source>Cannot save the case</source>
        <translation>Der Fall kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="162"/>
        <source>Loading %1...</source>
        <translation>%1 wird geladen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="163"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="169"/>
        <source>Loading...</source>
        <translation>Wird geladen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="179"/>
        <source>Case loaded</source>
        <translation>Fall geladen</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="180"/>
        <source>Case loaded with %n warning(s)</source>
        <translation>
            <numerusform>Fall mit %n Warnung geladen</numerusform>
            <numerusform>Fall mit %n Warnungen geladen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="189"/>
        <source>Loading cancelled</source>
        <translation>Laden abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="190"/>
        <source>Loading failed</source>
        <translation>Laden fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="192"/>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="218"/>
        <source>%1[*] - Diaphane</source>
        <translation>%1[*] - Diaphane</translation>
    </message>
    <message>
        <source>%1 - Diaphane</source>
        <translation type="vanished">%1 - Diaphane</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="226"/>
        <source>Too many transparent layers for the GPU memory budget: %n segment(s) not drawn</source>
        <translation>
            <numerusform>Zu viele transparente Schichten für das GPU-Speicherbudget: %n Segment nicht gezeichnet</numerusform>
            <numerusform>Zu viele transparente Schichten für das GPU-Speicherbudget: %n Segmente nicht gezeichnet</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="231"/>
        <source>%n pixel(s) with more than 4096 layers: the deepest may be missing</source>
        <translation>
            <numerusform>%n Pixel mit mehr als 4096 Schichten: die tiefsten fehlen womöglich</numerusform>
            <numerusform>%n Pixel mit mehr als 4096 Schichten: die tiefsten fehlen womöglich</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="235"/>
        <source>%1 fragments, up to %2 per pixel, %3 ms</source>
        <translation>%1 Fragmente, bis zu %2 pro Pixel, %3 ms</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderView</name>
    <message>
        <location filename="../ui/RenderView.cpp" line="73"/>
        <source>The 3D view needs OpenGL 4.5: %1</source>
        <translation>Die 3D-Ansicht benötigt OpenGL 4.5: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="81"/>
        <source>The volume cannot be shown: %1</source>
        <translation>Das Volumen kann nicht angezeigt werden: %1</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::SliceView</name>
    <message>
        <location filename="../ui/SliceView.cpp" line="79"/>
        <source>Slice %1 / %2</source>
        <translation>Schicht %1 / %2</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ViewControlsPanel</name>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="22"/>
        <source>Soft tissue</source>
        <translation>Weichteil</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="23"/>
        <source>Lung</source>
        <translation>Lunge</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="24"/>
        <source>Bone</source>
        <translation>Knochen</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="25"/>
        <source>Brain</source>
        <translation>Gehirn</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="26"/>
        <source>Liver</source>
        <translation>Leber</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="53"/>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="54"/>
        <source>Window preset</source>
        <translation>Fenster-Voreinstellung</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="58"/>
        <source>Level</source>
        <translation>Zentrum</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="62"/>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Meshes</source>
        <translation>Netze</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Hybrid</source>
        <translation>Hybrid</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Maximum intensity</source>
        <translation>Maximale Intensität</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Depth complexity</source>
        <translation>Tiefenkomplexität</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="72"/>
        <source>Render mode</source>
        <translation>Darstellungsmodus</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="79"/>
        <source>Choose...</source>
        <translation>Auswählen …</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="94"/>
        <source>Window level</source>
        <translation>Fensterzentrum</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="100"/>
        <source>Window width</source>
        <translation>Fensterbreite</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="113"/>
        <source>Window preset %1</source>
        <translation>Fenster-Voreinstellung %1</translation>
    </message>
</context>
</TS>
