<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Diagnostic</name>
    <message>
        <location filename="../ui/DiagnosticText.cpp" line="13"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="76"/>
        <source>file not found</source>
        <translation>Datei nicht gefunden</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="78"/>
        <source>cannot read: {reason}</source>
        <translation>Lesen nicht möglich: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="80"/>
        <source>unknown file format</source>
        <translation>unbekanntes Dateiformat</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="82"/>
        <source>truncated: {what} needs {expected}, the file has {actual}</source>
        <translation>abgeschnitten: {what} benötigt {expected}, die Datei hat {actual}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="85"/>
        <source>malformed: {reason}</source>
        <translation>fehlerhaft: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="87"/>
        <source>{what} needs {size}, over the limit of {limit}</source>
        <translation>{what} benötigt {size}, mehr als die Grenze von {limit}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="90"/>
        <source>size mismatch: {reason}</source>
        <translation>Größe stimmt nicht überein: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="92"/>
        <source>unsupported transfer syntax {uid} ({name})</source>
        <translation>nicht unterstützte Transfersyntax {uid} ({name})</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="94"/>
        <source>unsupported pixel data: {reason}</source>
        <translation>nicht unterstützte Pixeldaten: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="96"/>
        <source>cannot decode pixel data: {reason}</source>
        <translation>Pixeldaten können nicht dekodiert werden: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="98"/>
        <source>decompression stopped: {reason}</source>
        <translation>Dekomprimierung abgebrochen: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="100"/>
        <source>no image series found</source>
        <translation>keine Bildserie gefunden</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="102"/>
        <source>series {series} is not among the {count} series found</source>
        <translation>die Serie {series} ist nicht unter den {count} gefundenen Serien</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="105"/>
        <source>duplicate slice position at {position} mm along the normal</source>
        <translation>doppelte Schichtposition bei {position} mm entlang der Normalen</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="108"/>
        <source>slice spacing varies from {min} to {max} mm; slices are placed at their true positions</source>
        <translation>Schichtabstand schwankt zwischen {min} und {max} mm; die Schichten werden an ihren tatsächlichen Positionen platziert</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="112"/>
        <source>{count} slice(s) appear to be missing near {position} mm</source>
        <translation>vermutlich {count} fehlende Schicht(en) bei {position} mm</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="115"/>
        <source>gantry tilt of {degrees} degrees; the sheared geometry is kept</source>
        <translation>Gantry-Neigung von {degrees} Grad; die gescherte Geometrie wird beibehalten</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="118"/>
        <source>series split by geometry: {reason}</source>
        <translation>Serie nach Geometrie aufgeteilt: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="120"/>
        <source>file skipped: {reason}</source>
        <translation>Datei übersprungen: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="122"/>
        <source>{count} voxel value(s) outside the int16 range were clamped</source>
        <translation>{count} Voxelwert(e) außerhalb des int16-Bereichs auf den Bereich begrenzt</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="125"/>
        <source>DICOMDIR unusable, folder scanned instead: {reason}</source>
        <translation>DICOMDIR unbrauchbar, stattdessen wurde der Ordner durchsucht: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="128"/>
        <source>character set: {reason}</source>
        <translation>Zeichensatz: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="130"/>
        <source>{count} series found; using {chosen}</source>
        <translation>{count} Serien gefunden; {chosen} wird verwendet</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="132"/>
        <source>geometry mismatch: {reason}</source>
        <translation>Geometrie stimmt nicht überein: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="134"/>
        <source>mesh has no triangles</source>
        <translation>Netz enthält keine Dreiecke</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="136"/>
        <source>normals were missing and have been computed</source>
        <translation>Normalen fehlten und wurden berechnet</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="138"/>
        <source>coordinates: {reason}</source>
        <translation>Koordinaten: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="139"/>
        <source>units: {reason}</source>
        <translation>Einheiten: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="141"/>
        <source>segment &apos;{name}&apos; is empty</source>
        <translation>Segment „{name}“ ist leer</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="143"/>
        <source>invalid case file: {reason}</source>
        <translation>ungültige Falldatei: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="145"/>
        <source>the folder holds {count} case files ({files}); open one of them</source>
        <translation>der Ordner enthält {count} Falldateien ({files}); öffnen Sie eine davon</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="148"/>
        <source>cannot write: {reason}</source>
        <translation>Schreiben nicht möglich: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="149"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="151"/>
        <source>problem</source>
        <translation>Problem</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message numerus="yes">
        <location filename="../ui/RecentFiles.cpp" line="18"/>
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 und %n weitere</numerusform>
            <numerusform>%1 und %n weitere</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RecoveryPrompt</name>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="16"/>
        <source>Recover unsaved changes</source>
        <translation>Nicht gespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="17"/>
        <source>Diaphane did not quit normally. Changes to &quot;%1&quot; that were not saved were kept automatically (%2). Restore them?</source>
        <translation>Diaphane wurde nicht normal beendet. Nicht gespeicherte Änderungen an „%1“ wurden automatisch aufbewahrt (%2). Wiederherstellen?</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="22"/>
        <source>Restoring opens them as unsaved changes; your case file stays as it is until you save.</source>
        <translation>Beim Wiederherstellen werden sie als nicht gespeicherte Änderungen geöffnet; Ihre Falldatei bleibt unverändert, bis Sie speichern.</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="24"/>
        <source>Restore</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="26"/>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="36"/>
        <source>Cannot recover unsaved changes</source>
        <translation>Nicht gespeicherte Änderungen können nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="37"/>
        <source>The changes kept from a session that did not quit normally cannot be restored: %1
The file was moved to %2.</source>
        <translation>Die aufbewahrten Änderungen einer nicht normal beendeten Sitzung können nicht wiederhergestellt werden: %1
Die Datei wurde nach %2 verschoben.</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::AboutBox</name>
    <message>
        <location filename="../ui/AboutBox.cpp" line="17"/>
        <source>A workstation to review a CT or MR volume with the 3D models of the patient&apos;s tissues.</source>
        <translation>Eine Arbeitsstation zur Betrachtung eines CT- oder MR-Volumens mit den 3D-Modellen der Gewebe des Patienten.</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="19"/>
        <source>Not for diagnostic use.</source>
        <translation>Nicht für diagnostische Zwecke.</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="20"/>
        <source>Libraries:</source>
        <translation>Bibliotheken:</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="22"/>
        <source>OpenGL:</source>
        <translation>OpenGL:</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="27"/>
        <source>About Diaphane</source>
        <translation>Über Diaphane</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CaseAutosave</name>
    <message>
        <location filename="../ui/CaseAutosave.cpp" line="92"/>
        <source>No folder for autosaves at %1</source>
        <translation>Kein Ordner für automatische Sicherungen unter %1</translation>
    </message>
    <message>
        <location filename="../ui/CaseAutosave.cpp" line="97"/>
        <source>Cannot lock %1</source>
        <translation>%1 kann nicht gesperrt werden</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CasePanel</name>
    <message>
        <location filename="../ui/CasePanel.cpp" line="42"/>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="42"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="72"/>
        <source>Filter segments</source>
        <translation>Segmente filtern</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Opacity</source>
        <translation>Deckkraft</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="75"/>
        <source>Show</source>
        <translation>Einblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="77"/>
        <source>Show every segment in the list</source>
        <translation>Alle Segmente der Liste einblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="79"/>
        <source>Hide</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="81"/>
        <source>Hide every segment in the list</source>
        <translation>Alle Segmente der Liste ausblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="114"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="115"/>
        <source>Patient ID</source>
        <translation>Patienten-ID</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="116"/>
        <source>Study</source>
        <translation>Studie</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="117"/>
        <source>Study date</source>
        <translation>Studiendatum</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="118"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="119"/>
        <source>Modality</source>
        <translation>Modalität</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="120"/>
        <source>Manufacturer</source>
        <translation>Hersteller</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="121"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="124"/>
        <source>Dimensions</source>
        <translation>Abmessungen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="126"/>
        <source>Spacing (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="156"/>
        <source>Choose the colour of %1</source>
        <translation>Farbe von %1 wählen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="165"/>
        <location filename="../ui/CasePanel.cpp" line="172"/>
        <source>Opacity of %1</source>
        <translation>Deckkraft von %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="202"/>
        <source>%1 of %2 shown</source>
        <translation>%1 von %2 angezeigt</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="215"/>
        <source>Show %1</source>
        <translation>%1 einblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="215"/>
        <source>Hide %1</source>
        <translation>%1 ausblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="223"/>
        <location filename="../ui/CasePanel.cpp" line="232"/>
        <source>Colour of %1</source>
        <translation>Farbe von %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="246"/>
        <source>Show listed segments</source>
        <translation>Aufgelistete Segmente einblenden</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="246"/>
        <source>Hide listed segments</source>
        <translation>Aufgelistete Segmente ausblenden</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ExportAnnotation</name>
    <message>
        <location filename="../ui/ExportAnnotation.cpp" line="55"/>
        <source>Not for diagnostic use</source>
        <translation>Nicht für diagnostische Zwecke</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ExportDialog</name>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="26"/>
        <source>Export image</source>
        <translation>Bild exportieren</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>3D view</source>
        <translation>3D-Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Axial</source>
        <translation>Axial</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Coronal</source>
        <translation>Koronal</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Sagittal</source>
        <translation>Sagittal</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="35"/>
        <source>Patient and study text</source>
        <translation>Patienten- und Studienangaben</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="38"/>
        <source>&quot;Not for diagnostic use&quot; mark</source>
        <translation>Vermerk „Nicht für diagnostische Zwecke“</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="45"/>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="46"/>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="47"/>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::FrameStatusText</name>
    <message numerus="yes">
        <location filename="../ui/FrameStatusText.cpp" line="19"/>
        <source>Too many transparent layers for the GPU memory budget: %n segment(s) not drawn</source>
        <translation>
            <numerusform>Zu viele transparente Schichten für das GPU-Speicherbudget: %n Segment nicht gezeichnet</numerusform>
            <numerusform>Zu viele transparente Schichten für das GPU-Speicherbudget: %n Segmente nicht gezeichnet</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/FrameStatusText.cpp" line="24"/>
        <source>%n pixel(s) with more than 4096 layers: the deepest may be missing</source>
        <translation>
            <numerusform>%n Pixel mit mehr als 4096 Schichten: die tiefsten fehlen womöglich</numerusform>
            <numerusform>%n Pixel mit mehr als 4096 Schichten: die tiefsten fehlen womöglich</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="29"/>
        <source>Frame %1 ms (surfaces %2, resolve %3) · every mesh opaque: no fragment lists</source>
        <translation>Bild %1 ms (Oberflächen %2, Auflösung %3) · alle Netze undurchsichtig: keine Fragmentlisten</translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="35"/>
        <source>Frame %1 ms (depth %2, lists %3, resolve %4) · %5 fragments, ≤ %6 per pixel · nodes %7/%8 MiB</source>
        <translation>Bild %1 ms (Tiefe %2, Listen %3, Auflösung %4) · %5 Fragmente, ≤ %6 pro Pixel · Knoten %7/%8 MiB</translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="51"/>
        <source>Refining to full quality: %1 % (showing %2 % resolution, step × %3)</source>
        <translation>Verfeinerung zur vollen Qualität: %1 % (angezeigt mit %2 % Auflösung, Schritt × %3)</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::HeadsetSupport</name>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="16"/>
        <source>No OpenXR runtime is installed or running (%1). Start Monado or SteamVR with the headset connected, then open this menu again.</source>
        <translation>Keine OpenXR-Laufzeit ist installiert oder gestartet (%1). Starten Sie Monado oder SteamVR mit angeschlossenem Headset und öffnen Sie dieses Menü erneut.</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="21"/>
        <source>The OpenXR runtime cannot show OpenGL frames (%1).</source>
        <translation>Die OpenXR-Laufzeit kann keine OpenGL-Bilder anzeigen (%1).</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="24"/>
        <source>The OpenXR runtime failed to answer (%1).</source>
        <translation>Die OpenXR-Laufzeit antwortet nicht (%1).</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="28"/>
        <source>This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).</source>
        <translation>Diese Version von Diaphane hat keine OpenXR-Unterstützung (gebaut mit DIAPHANE_WITH_OPENXR aus).</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::MainWindow</name>
    <message>
        <location filename="../ui/MainWindow.cpp" line="410"/>
        <source>Diaphane</source>
        <translation>Diaphane</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="152"/>
        <source>Case</source>
        <translation>Fall</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="103"/>
        <source>No case open</source>
        <translation>Kein Fall geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="168"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="164"/>
        <source>Opened</source>
        <translation>Geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="509"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="516"/>
        <source>The case has changes that are not saved. Save them first?</source>
        <translation>Der Fall hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="208"/>
        <location filename="../ui/MainWindow.cpp" line="386"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="209"/>
        <source>&amp;Open files...</source>
        <translation>Dateien ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="210"/>
        <source>Open &amp;DICOM folder...</source>
        <translation>&amp;DICOM-Ordner öffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="216"/>
        <source>Save case &amp;as...</source>
        <translation>Fall speichern &amp;unter...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="220"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="196"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="88"/>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="156"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="160"/>
        <source>Render</source>
        <translation>Darstellung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="197"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="200"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="211"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="215"/>
        <source>&amp;Save case</source>
        <translation>Fall &amp;speichern</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="217"/>
        <source>&amp;Export image...</source>
        <translation>Bild &amp;exportieren...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="224"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>3D only</source>
        <translation>Nur 3D</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>2 × 2</source>
        <translation>2 × 2</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>3D with three slices</source>
        <translation>3D mit drei Schichten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="238"/>
        <source>Standard &amp;views</source>
        <translation>Standard&amp;ansichten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="240"/>
        <location filename="../ui/MainWindow.cpp" line="251"/>
        <source>Anterior</source>
        <translation>Anterior</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="241"/>
        <source>Posterior</source>
        <translation>Posterior</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="242"/>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="243"/>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="244"/>
        <source>Superior</source>
        <translation>Superior</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="245"/>
        <source>Inferior</source>
        <translation>Inferior</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="250"/>
        <source>&amp;Reset 3D view</source>
        <translation>3D-Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="257"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="261"/>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="278"/>
        <source>&amp;Stereo</source>
        <translation>S&amp;tereo</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="283"/>
        <source>&amp;Off</source>
        <translation>&amp;Aus</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="284"/>
        <source>&amp;Side by side</source>
        <translation>&amp;Nebeneinander</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>&amp;Anaglyph (red-cyan)</source>
        <translation>&amp;Anaglyphe (Rot-Cyan)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="301"/>
        <source>&amp;Headset (OpenXR)</source>
        <translation>&amp;Headset (OpenXR)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="320"/>
        <source>Shows the case in the headset and mirrors it here</source>
        <translation>Zeigt den Fall im Headset und spiegelt ihn hier</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="330"/>
        <source>Headset session started</source>
        <translation>Headset-Sitzung gestartet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="335"/>
        <source>Headset</source>
        <translation>Headset</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="340"/>
        <source>Headset session ended</source>
        <translation>Headset-Sitzung beendet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="341"/>
        <source>Headset session ended: %1</source>
        <translation>Headset-Sitzung beendet: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="351"/>
        <source>Move ROI (headset)</source>
        <translation>ROI verschieben (Headset)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="360"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="361"/>
        <source>&amp;About Diaphane</source>
        <translation>&amp;Über Diaphane</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="438"/>
        <source>View %1</source>
        <translation>Ansicht %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="439"/>
        <source>Bookmark view</source>
        <translation>Ansicht merken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="449"/>
        <source>Go to %1</source>
        <translation>Zu %1 wechseln</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="459"/>
        <source>Show %1</source>
        <translation>%1 einblenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="459"/>
        <source>Hide %1</source>
        <translation>%1 ausblenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="471"/>
        <source>No segment under the cursor</source>
        <translation>Kein Segment unter dem Mauszeiger</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="477"/>
        <source>Picked %1</source>
        <translation>%1 ausgewählt</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="541"/>
        <source>Open case, volume, meshes or segmentation</source>
        <translation>Fall, Volumen, Netze oder Segmentierung öffnen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="542"/>
        <source>Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;All files (*)</source>
        <translation>Unterstützte Dateien (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="548"/>
        <source>Open DICOM folder</source>
        <translation>DICOM-Ordner öffnen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="562"/>
        <source>Save case</source>
        <translation>Fall speichern</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="563"/>
        <source>Diaphane case (*.diaphane.json)</source>
        <translation>Diaphane-Fall (*.diaphane.json)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="581"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="801"/>
        <source>Recovered changes</source>
        <translation>Wiederhergestellte Änderungen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="808"/>
        <source>Recovered the unsaved changes</source>
        <translation>Die nicht gespeicherten Änderungen wurden wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="556"/>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <source>Cannot save the case</source>
        <translation>Der Fall kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="592"/>
        <source>Export image</source>
        <translation>Bild exportieren</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="592"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="595"/>
        <source>Cannot export the image</source>
        <translation>Das Bild kann nicht exportiert werden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="618"/>
        <source>The 3D view cannot render: %1</source>
        <translation>Die 3D-Ansicht kann nicht dargestellt werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="622"/>
        <source>Cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="625"/>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="632"/>
        <source>The open case has changes that are not saved. Save them first?</source>
        <translation>Der geöffnete Fall hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="642"/>
        <source>Loading %1...</source>
        <translation>%1 wird geladen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="643"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="649"/>
        <source>Loading...</source>
        <translation>Wird geladen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="665"/>
        <source>Case loaded</source>
        <translation>Fall geladen</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="666"/>
        <source>Case loaded with %n warning(s)</source>
        <translation>
            <numerusform>Fall mit %n Warnung geladen</numerusform>
            <numerusform>Fall mit %n Warnungen geladen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="675"/>
        <source>Loading cancelled</source>
        <translation>Laden abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="676"/>
        <source>Loading failed</source>
        <translation>Laden fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="680"/>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="409"/>
        <source>%1[*] - Diaphane</source>
        <translation>%1[*] - Diaphane</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RecentFiles</name>
    <message>
        <location filename="../ui/RecentFiles.cpp" line="59"/>
        <source>No recent files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <location filename="../ui/RecentFiles.cpp" line="63"/>
        <source>Clear the list</source>
        <translation>Liste leeren</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderPanel</name>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="35"/>
        <source>Black</source>
        <translation>Schwarz</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="36"/>
        <source>Dark grey</source>
        <translation>Dunkelgrau</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="37"/>
        <source>Light grey</source>
        <translation>Hellgrau</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="38"/>
        <source>White</source>
        <translation>Weiß</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="47"/>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="49"/>
        <source>Side by side</source>
        <translation>Nebeneinander</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="51"/>
        <source>Anaglyph (red-cyan)</source>
        <translation>Anaglyphe (Rot-Cyan)</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="63"/>
        <source>Gradient shading of the volume</source>
        <translation>Gradientenschattierung des Volumens</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="68"/>
        <source>Shading on</source>
        <translation>Schattierung ein</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="68"/>
        <source>Shading off</source>
        <translation>Schattierung aus</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="73"/>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="74"/>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="75"/>
        <source>Ray step</source>
        <translation>Abtastschritt</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="78"/>
        <location filename="../ui/RenderPanel.cpp" line="183"/>
        <source>Background</source>
        <translation>Hintergrund</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="79"/>
        <source>Stereo</source>
        <translation>Stereo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="80"/>
        <source>Eye distance</source>
        <translation>Augenabstand</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Meshes</source>
        <translation>Netze</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Hybrid</source>
        <translation>Hybrid</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Maximum intensity</source>
        <translation>Maximale Intensität</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Depth complexity</source>
        <translation>Tiefenkomplexität</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="94"/>
        <source>Render mode</source>
        <translation>Darstellungsmodus</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Fast</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Standard</source>
        <translation>Standard</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Fine</source>
        <translation>Fein</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Custom</source>
        <translation>Benutzerdefiniert</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="108"/>
        <location filename="../ui/RenderPanel.cpp" line="203"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="118"/>
        <source>Pre-integrated classification</source>
        <translation>Vorintegrierte Klassifikation</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="164"/>
        <source>Other colour...</source>
        <translation>Andere Farbe...</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="175"/>
        <source>Background colour</source>
        <translation>Hintergrundfarbe</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="192"/>
        <source>Shows the 3D view as a stereo pair: side by side for a 3D screen or a viewer, as an anaglyph for red-cyan glasses</source>
        <translation>Zeigt die 3D-Ansicht als Stereopaar: nebeneinander für einen 3D-Bildschirm oder Betrachter, als Anaglyphe für Rot-Cyan-Brillen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="198"/>
        <source>The distance between the two eyes&apos; cameras (interpupillary distance); objects at the focal point appear on the screen</source>
        <translation>Der Abstand der Kameras beider Augen (Pupillenabstand); Objekte im Brennpunkt erscheinen in der Bildschirmebene</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="246"/>
        <source>Saved views: double-click to go there, edit a name to rename it</source>
        <translation>Gespeicherte Ansichten: Doppelklick wechselt zur Ansicht, Namen bearbeiten benennt sie um</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="250"/>
        <source>Bookmark view</source>
        <translation>Ansicht merken</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="253"/>
        <source>Go</source>
        <translation>Aufrufen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="258"/>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="280"/>
        <source>Rename bookmark</source>
        <translation>Lesezeichen umbenennen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="287"/>
        <source>Delete bookmark</source>
        <translation>Lesezeichen löschen</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderView</name>
    <message>
        <location filename="../ui/RenderView.cpp" line="101"/>
        <source>The 3D view&apos;s OpenGL context was replaced; the headset session ended.</source>
        <translation>Der OpenGL-Kontext der 3D-Ansicht wurde ersetzt; die Headset-Sitzung wurde beendet.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="110"/>
        <source>The headset session ended because another case was opened.</source>
        <translation>Die Headset-Sitzung wurde beendet, weil ein anderer Fall geöffnet wurde.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="167"/>
        <source>View from %1</source>
        <translation>Standardansicht: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="199"/>
        <source>The 3D view needs OpenGL 4.5: %1</source>
        <translation>Die 3D-Ansicht benötigt OpenGL 4.5: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="226"/>
        <source>The volume cannot be shown: %1</source>
        <translation>Das Volumen kann nicht angezeigt werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="331"/>
        <source>Open a case first.</source>
        <translation>Öffnen Sie zuerst einen Fall.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="338"/>
        <source>The headset session cannot start: %1</source>
        <translation>Die Headset-Sitzung kann nicht starten: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="406"/>
        <source>Headset view</source>
        <translation>Headset-Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="413"/>
        <source>This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).</source>
        <translation>Diese Version von Diaphane hat keine OpenXR-Unterstützung (gebaut mit DIAPHANE_WITH_OPENXR aus).</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="446"/>
        <source>The graphics driver reset the GPU; the 3D view was rebuilt.</source>
        <translation>Der Grafiktreiber hat die GPU zurückgesetzt; die 3D-Ansicht wurde neu aufgebaut.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="448"/>
        <source>The volume (%1 × %2 × %3) is larger than the GPU can hold; it is shown resampled to %4 × %5 × %6.</source>
        <translation>Das Volumen (%1 × %2 × %3) ist größer, als die GPU aufnehmen kann; es wird auf %4 × %5 × %6 umgetastet angezeigt.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="461"/>
        <source>The GPU ran out of memory for the volume texture (%1 MiB): the volume is not shown.</source>
        <translation>Der GPU-Speicher reichte nicht für die Volumentextur (%1 MiB): das Volumen wird nicht angezeigt.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="466"/>
        <source>The GPU ran out of memory for the fragment lists (%1 MiB): fewer transparent layers fit.</source>
        <translation>Der GPU-Speicher reichte nicht für die Fragmentlisten (%1 MiB): es passen weniger transparente Schichten hinein.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="471"/>
        <source>The GPU ran out of memory for the frame buffers (%1 MiB): the 3D view cannot be drawn at this size.</source>
        <translation>Der GPU-Speicher reichte nicht für die Bildpuffer (%1 MiB): die 3D-Ansicht kann in dieser Größe nicht gezeichnet werden.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="610"/>
        <source>Rotate view</source>
        <translation>Ansicht drehen</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="610"/>
        <source>Pan view</source>
        <translation>Ansicht verschieben</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="629"/>
        <source>Hide %1</source>
        <translation>%1 ausblenden</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="645"/>
        <source>Zoom view</source>
        <translation>Ansicht zoomen</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::SliceView</name>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Axial</source>
        <translation>Axial</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Coronal</source>
        <translation>Koronal</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Sagittal</source>
        <translation>Sagittal</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="336"/>
        <source>W %1  L %2</source>
        <translation>B %1  Z %2</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="340"/>
        <source>Slice %1 / %2 (%3 mm)</source>
        <translation>Schicht %1 / %2 (%3 mm)</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="421"/>
        <source>HU %1 at (%2, %3, %4) mm</source>
        <translation>HU %1 bei (%2, %3, %4) mm</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="459"/>
        <source>Window and level</source>
        <translation>Fensterbreite und -zentrum</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="468"/>
        <source>Move region of interest</source>
        <translation>Interessenbereich verschieben</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="468"/>
        <source>Resize region of interest</source>
        <translation>Größe des Interessenbereichs ändern</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::TransferFunctionEditor</name>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="42"/>
        <source>Drag a point to move it, click to add one, right-click or Delete to remove it, double-click to change its colour.</source>
        <translation>Punkt ziehen, um ihn zu verschieben; klicken, um einen hinzuzufügen; Rechtsklick oder Entf, um ihn zu entfernen; Doppelklick, um seine Farbe zu ändern.</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="188"/>
        <source>Transfer function point</source>
        <translation>Transferfunktionspunkt</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="201"/>
        <source>Add transfer function point</source>
        <translation>Transferfunktionspunkt hinzufügen</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="211"/>
        <source>Remove transfer function point</source>
        <translation>Transferfunktionspunkt entfernen</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="216"/>
        <source>Point colour</source>
        <translation>Punktfarbe</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="228"/>
        <source>Transfer function point colour</source>
        <translation>Farbe des Transferfunktionspunkts</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="307"/>
        <location filename="../ui/TransferFunctionEditor.cpp" line="308"/>
        <source>%1 HU</source>
        <translation>%1 HU</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="311"/>
        <source>Opacity</source>
        <translation>Deckkraft</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::VolumePanel</name>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="38"/>
        <source>Soft tissue</source>
        <translation>Weichteile</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="39"/>
        <source>Lung</source>
        <translation>Lunge</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="40"/>
        <source>Bone</source>
        <translation>Knochen</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="41"/>
        <source>Brain</source>
        <translation>Gehirn</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="42"/>
        <source>Liver</source>
        <translation>Leber</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="51"/>
        <source>CT soft tissue</source>
        <translation>CT-Weichteile</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="53"/>
        <source>CT bone</source>
        <translation>CT-Knochen</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="54"/>
        <source>CT vessels (contrast)</source>
        <translation>CT-Gefäße (Kontrastmittel)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="56"/>
        <source>CT lung</source>
        <translation>CT-Lunge</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="57"/>
        <source>MR default</source>
        <translation>MR-Standard</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="121"/>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="124"/>
        <source>Choose...</source>
        <translation>Auswählen...</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="140"/>
        <source>Window level</source>
        <translation>Fensterzentrum</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="147"/>
        <source>Window width</source>
        <translation>Fensterbreite</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="157"/>
        <location filename="../ui/VolumePanel.cpp" line="217"/>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="158"/>
        <source>Level</source>
        <translation>Zentrum</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="159"/>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="169"/>
        <source>Window preset %1</source>
        <translation>Fenster-Voreinstellung %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="185"/>
        <source>Transfer function</source>
        <translation>Transferfunktion</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="186"/>
        <source>Colour and opacity by value</source>
        <translation>Farbe und Deckkraft nach Wert</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="192"/>
        <source>Transfer function on</source>
        <translation>Transferfunktion ein</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="192"/>
        <source>Transfer function off</source>
        <translation>Transferfunktion aus</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="196"/>
        <source>Custom</source>
        <translation>Benutzerdefiniert</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="210"/>
        <location filename="../ui/VolumePanel.cpp" line="221"/>
        <source>Greyscale opacity</source>
        <translation>Graustufen-Deckkraft</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="237"/>
        <source>Transfer function preset %1</source>
        <translation>Transferfunktions-Voreinstellung %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="264"/>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="270"/>
        <location filename="../ui/VolumePanel.cpp" line="291"/>
        <source>Hue</source>
        <translation>Farbton</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="274"/>
        <location filename="../ui/VolumePanel.cpp" line="292"/>
        <source>Saturation</source>
        <translation>Sättigung</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="277"/>
        <location filename="../ui/VolumePanel.cpp" line="293"/>
        <source>Brightness</source>
        <translation>Helligkeit</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="280"/>
        <location filename="../ui/VolumePanel.cpp" line="294"/>
        <source>Contrast</source>
        <translation>Kontrast</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="282"/>
        <location filename="../ui/VolumePanel.cpp" line="288"/>
        <source>Reset colour</source>
        <translation>Farbe zurücksetzen</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="312"/>
        <source>Region of interest</source>
        <translation>Interessenbereich</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="313"/>
        <source>Clip to the region</source>
        <translation>Auf den Bereich zuschneiden</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="319"/>
        <source>ROI on</source>
        <translation>ROI ein</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="319"/>
        <source>ROI off</source>
        <translation>ROI aus</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="323"/>
        <source>Box</source>
        <translation>Quader</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="323"/>
        <source>Sphere</source>
        <translation>Kugel</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="328"/>
        <source>ROI shape</source>
        <translation>ROI-Form</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="330"/>
        <source>Clip meshes too</source>
        <translation>Auch Netze zuschneiden</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="336"/>
        <source>ROI mesh clipping</source>
        <translation>ROI-Zuschnitt der Netze</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="341"/>
        <source>Shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="354"/>
        <source>x (L)</source>
        <translation>x (L)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="354"/>
        <source>y (P)</source>
        <translation>y (P)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="354"/>
        <source>z (S)</source>
        <translation>z (S)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Centre (mm)</source>
        <translation>Mittelpunkt (mm)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Size (mm)</source>
        <translation>Größe (mm)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Rotation (°)</source>
        <translation>Drehung (°)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="399"/>
        <source>ROI centre</source>
        <translation>ROI-Mittelpunkt</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="403"/>
        <source>ROI size</source>
        <translation>ROI-Größe</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="407"/>
        <source>ROI rotation</source>
        <translation>ROI-Drehung</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="423"/>
        <source>Fit to segment</source>
        <translation>An Segment anpassen</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="439"/>
        <source>Segment %1</source>
        <translation>Segment %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="463"/>
        <source>Fit ROI to segment</source>
        <translation>ROI an Segment anpassen</translation>
    </message>
</context>
</TS>
