<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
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
        <translation>Campo</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="23"/>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="27"/>
        <source>Filter segments</source>
        <translation>Filtrar segmentos</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="31"/>
        <source>Segment</source>
        <translation>Segmento</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="31"/>
        <source>Triangles</source>
        <translation>Triángulos</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="56"/>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="57"/>
        <source>Patient ID</source>
        <translation>ID del paciente</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="58"/>
        <source>Study</source>
        <translation>Estudio</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="59"/>
        <source>Study date</source>
        <translation>Fecha del estudio</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="60"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="61"/>
        <source>Modality</source>
        <translation>Modalidad</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="62"/>
        <source>Manufacturer</source>
        <translation>Fabricante</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="63"/>
        <source>Format</source>
        <translation>Formato</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="66"/>
        <source>Dimensions</source>
        <translation>Dimensiones</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="67"/>
        <source>Spacing (mm)</source>
        <translation>Espaciado (mm)</translation>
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
        <translation>Caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="43"/>
        <source>No case open</source>
        <translation>Ningún caso abierto</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="59"/>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="63"/>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="67"/>
        <source>Opened</source>
        <translation>Abierto</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="95"/>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="95"/>
        <source>The case has changes that are not saved. Save them first?</source>
        <translation>El caso tiene cambios sin guardar. ¿Guardarlos primero?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="112"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="113"/>
        <source>&amp;Open files...</source>
        <translation>&amp;Abrir archivos...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="114"/>
        <source>Open &amp;DICOM folder...</source>
        <translation>Abrir carpeta &amp;DICOM...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="115"/>
        <source>Save case &amp;as...</source>
        <translation>Guardar caso &amp;como...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="117"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="118"/>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="119"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="122"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="129"/>
        <source>Open case, volume, meshes or segmentation</source>
        <translation>Abrir caso, volumen, mallas o segmentación</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="130"/>
        <source>Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;All files (*)</source>
        <translation>Archivos compatibles (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="136"/>
        <source>Open DICOM folder</source>
        <translation>Abrir carpeta DICOM</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="142"/>
        <source>Save case</source>
        <translation>Guardar caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="143"/>
        <source>Diaphane case (*.diaphane.json)</source>
        <translation>Caso de Diaphane (*.diaphane.json)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="148"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="150"/>
        <source>Cannot save the case</source>
        <translation>No se puede guardar el caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="162"/>
        <source>Loading %1...</source>
        <translation>Cargando %1...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="163"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="169"/>
        <source>Loading...</source>
        <translation>Cargando...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="179"/>
        <source>Case loaded</source>
        <translation>Caso cargado</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="180"/>
        <source>Case loaded with %n warning(s)</source>
        <translation>
            <numerusform>Caso cargado con %n advertencia</numerusform>
            <numerusform>Caso cargado con %n advertencias</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="189"/>
        <source>Loading cancelled</source>
        <translation>Carga cancelada</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="190"/>
        <source>Loading failed</source>
        <translation>La carga ha fallado</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="192"/>
        <source>Cannot open</source>
        <translation>No se puede abrir</translation>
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
            <numerusform>Demasiadas capas transparentes para la memoria de la GPU: %n segmento no dibujado</numerusform>
            <numerusform>Demasiadas capas transparentes para la memoria de la GPU: %n segmentos no dibujados</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="231"/>
        <source>%n pixel(s) with more than 4096 layers: the deepest may be missing</source>
        <translation>
            <numerusform>%n píxel con más de 4096 capas: pueden faltar las más profundas</numerusform>
            <numerusform>%n píxeles con más de 4096 capas: pueden faltar las más profundas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="235"/>
        <source>%1 fragments, up to %2 per pixel, %3 ms</source>
        <translation>%1 fragmentos, hasta %2 por píxel, %3 ms</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderView</name>
    <message>
        <location filename="../ui/RenderView.cpp" line="73"/>
        <source>The 3D view needs OpenGL 4.5: %1</source>
        <translation>La vista 3D necesita OpenGL 4.5: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="81"/>
        <source>The volume cannot be shown: %1</source>
        <translation>No se puede mostrar el volumen: %1</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::SliceView</name>
    <message>
        <location filename="../ui/SliceView.cpp" line="79"/>
        <source>Slice %1 / %2</source>
        <translation>Corte %1 / %2</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ViewControlsPanel</name>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="22"/>
        <source>Soft tissue</source>
        <translation>Tejido blando</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="23"/>
        <source>Lung</source>
        <translation>Pulmón</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="24"/>
        <source>Bone</source>
        <translation>Hueso</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="25"/>
        <source>Brain</source>
        <translation>Cerebro</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="26"/>
        <source>Liver</source>
        <translation>Hígado</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="53"/>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="54"/>
        <source>Window preset</source>
        <translation>Ventana predefinida</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="58"/>
        <source>Level</source>
        <translation>Nivel</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="62"/>
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Meshes</source>
        <translation>Mallas</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Hybrid</source>
        <translation>Híbrido</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Maximum intensity</source>
        <translation>Intensidad máxima</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Depth complexity</source>
        <translation>Complejidad de profundidad</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="72"/>
        <source>Render mode</source>
        <translation>Modo de render</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="79"/>
        <source>Choose...</source>
        <translation>Elegir...</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="94"/>
        <source>Window level</source>
        <translation>Nivel de ventana</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="100"/>
        <source>Window width</source>
        <translation>Anchura de ventana</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="113"/>
        <source>Window preset %1</source>
        <translation>Ventana predefinida %1</translation>
    </message>
</context>
</TS>
