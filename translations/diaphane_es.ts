<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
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
        <translation>archivo no encontrado</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="78"/>
        <source>cannot read: {reason}</source>
        <translation>no se puede leer: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="80"/>
        <source>unknown file format</source>
        <translation>formato de archivo desconocido</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="82"/>
        <source>truncated: {what} needs {expected}, the file has {actual}</source>
        <translation>truncado: {what} necesita {expected}, el archivo tiene {actual}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="85"/>
        <source>malformed: {reason}</source>
        <translation>mal formado: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="87"/>
        <source>{what} needs {size}, over the limit of {limit}</source>
        <translation>{what} necesita {size}, por encima del límite de {limit}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="90"/>
        <source>size mismatch: {reason}</source>
        <translation>tamaño no coincidente: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="92"/>
        <source>unsupported transfer syntax {uid} ({name})</source>
        <translation>sintaxis de transferencia no compatible {uid} ({name})</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="94"/>
        <source>unsupported pixel data: {reason}</source>
        <translation>datos de píxel no compatibles: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="96"/>
        <source>cannot decode pixel data: {reason}</source>
        <translation>no se pueden decodificar los datos de píxel: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="98"/>
        <source>decompression stopped: {reason}</source>
        <translation>descompresión detenida: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="100"/>
        <source>no image series found</source>
        <translation>no se encontró ninguna serie de imágenes</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="102"/>
        <source>series {series} is not among the {count} series found</source>
        <translation>la serie {series} no está entre las {count} series encontradas</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="105"/>
        <source>duplicate slice position at {position} mm along the normal</source>
        <translation>posición de corte duplicada en {position} mm a lo largo de la normal</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="108"/>
        <source>slice spacing varies from {min} to {max} mm; slices are placed at their true positions</source>
        <translation>el espaciado entre cortes varía de {min} a {max} mm; los cortes se colocan en sus posiciones reales</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="112"/>
        <source>{count} slice(s) appear to be missing near {position} mm</source>
        <translation>posible falta de {count} corte(s) cerca de {position} mm</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="115"/>
        <source>gantry tilt of {degrees} degrees; the sheared geometry is kept</source>
        <translation>inclinación del gantry de {degrees} grados; se conserva la geometría cizallada</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="118"/>
        <source>series split by geometry: {reason}</source>
        <translation>serie dividida por geometría: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="120"/>
        <source>file skipped: {reason}</source>
        <translation>archivo omitido: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="122"/>
        <source>{count} voxel value(s) outside the int16 range were clamped</source>
        <translation>{count} valor(es) de vóxel fuera del rango int16 recortado(s)</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="125"/>
        <source>DICOMDIR unusable, folder scanned instead: {reason}</source>
        <translation>DICOMDIR inutilizable, se ha examinado la carpeta en su lugar: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="128"/>
        <source>character set: {reason}</source>
        <translation>juego de caracteres: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="130"/>
        <source>{count} series found; using {chosen}</source>
        <translation>{count} series encontradas; se usa {chosen}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="132"/>
        <source>geometry mismatch: {reason}</source>
        <translation>geometría no coincidente: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="134"/>
        <source>mesh has no triangles</source>
        <translation>la malla no tiene triángulos</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="136"/>
        <source>normals were missing and have been computed</source>
        <translation>faltaban las normales y se han calculado</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="138"/>
        <source>coordinates: {reason}</source>
        <translation>coordenadas: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="139"/>
        <source>units: {reason}</source>
        <translation>unidades: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="141"/>
        <source>segment &apos;{name}&apos; is empty</source>
        <translation>el segmento «{name}» está vacío</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="143"/>
        <source>invalid case file: {reason}</source>
        <translation>archivo de caso no válido: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="145"/>
        <source>the folder holds {count} case files ({files}); open one of them</source>
        <translation>la carpeta contiene {count} archivos de caso ({files}); abra uno de ellos</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="148"/>
        <source>cannot write: {reason}</source>
        <translation>no se puede escribir: {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="149"/>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="151"/>
        <source>problem</source>
        <translation>problema</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message numerus="yes">
        <location filename="../ui/RecentFiles.cpp" line="18"/>
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 y %n más</numerusform>
            <numerusform>%1 y %n más</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RecoveryPrompt</name>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="16"/>
        <source>Recover unsaved changes</source>
        <translation>Recuperar los cambios no guardados</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="17"/>
        <source>Diaphane did not quit normally. Changes to &quot;%1&quot; that were not saved were kept automatically (%2). Restore them?</source>
        <translation>Diaphane no se cerró con normalidad. Los cambios no guardados de «%1» se conservaron automáticamente (%2). ¿Restaurarlos?</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="22"/>
        <source>Restoring opens them as unsaved changes; your case file stays as it is until you save.</source>
        <translation>Al restaurarlos se abren como cambios no guardados; su archivo de caso no cambia hasta que guarde.</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="24"/>
        <source>Restore</source>
        <translation>Restaurar</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="26"/>
        <source>Discard</source>
        <translation>Descartar</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="36"/>
        <source>Cannot recover unsaved changes</source>
        <translation>No se pueden recuperar los cambios no guardados</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="37"/>
        <source>The changes kept from a session that did not quit normally cannot be restored: %1
The file was moved to %2.</source>
        <translation>Los cambios conservados de una sesión que no se cerró con normalidad no se pueden restaurar: %1
El archivo se movió a %2.</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::AboutBox</name>
    <message>
        <location filename="../ui/AboutBox.cpp" line="17"/>
        <source>A workstation to review a CT or MR volume with the 3D models of the patient&apos;s tissues.</source>
        <translation>Una estación de trabajo para revisar un volumen de TC o RM con los modelos 3D de los tejidos del paciente.</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="19"/>
        <source>Not for diagnostic use.</source>
        <translation>No apto para uso diagnóstico.</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="20"/>
        <source>Libraries:</source>
        <translation>Bibliotecas:</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="22"/>
        <source>OpenGL:</source>
        <translation>OpenGL:</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="27"/>
        <source>About Diaphane</source>
        <translation>Acerca de Diaphane</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CaseAutosave</name>
    <message>
        <location filename="../ui/CaseAutosave.cpp" line="92"/>
        <source>No folder for autosaves at %1</source>
        <translation>No hay carpeta para los guardados automáticos en %1</translation>
    </message>
    <message>
        <location filename="../ui/CaseAutosave.cpp" line="97"/>
        <source>Cannot lock %1</source>
        <translation>No se puede bloquear %1</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CasePanel</name>
    <message>
        <location filename="../ui/CasePanel.cpp" line="42"/>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="42"/>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="72"/>
        <source>Filter segments</source>
        <translation>Filtrar segmentos</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Segment</source>
        <translation>Segmento</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Triangles</source>
        <translation>Triángulos</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Opacity</source>
        <translation>Opacidad</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="75"/>
        <source>Show</source>
        <translation>Mostrar</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="77"/>
        <source>Show every segment in the list</source>
        <translation>Mostrar todos los segmentos de la lista</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="79"/>
        <source>Hide</source>
        <translation>Ocultar</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="81"/>
        <source>Hide every segment in the list</source>
        <translation>Ocultar todos los segmentos de la lista</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="114"/>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="115"/>
        <source>Patient ID</source>
        <translation>ID del paciente</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="116"/>
        <source>Study</source>
        <translation>Estudio</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="117"/>
        <source>Study date</source>
        <translation>Fecha del estudio</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="118"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="119"/>
        <source>Modality</source>
        <translation>Modalidad</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="120"/>
        <source>Manufacturer</source>
        <translation>Fabricante</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="121"/>
        <source>Format</source>
        <translation>Formato</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="124"/>
        <source>Dimensions</source>
        <translation>Dimensiones</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="126"/>
        <source>Spacing (mm)</source>
        <translation>Espaciado (mm)</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="156"/>
        <source>Choose the colour of %1</source>
        <translation>Elegir el color de %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="165"/>
        <location filename="../ui/CasePanel.cpp" line="172"/>
        <source>Opacity of %1</source>
        <translation>Opacidad de %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="202"/>
        <source>%1 of %2 shown</source>
        <translation>%1 de %2 mostrados</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="215"/>
        <source>Show %1</source>
        <translation>Mostrar %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="215"/>
        <source>Hide %1</source>
        <translation>Ocultar %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="223"/>
        <location filename="../ui/CasePanel.cpp" line="232"/>
        <source>Colour of %1</source>
        <translation>Color de %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="246"/>
        <source>Show listed segments</source>
        <translation>Mostrar los segmentos listados</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="246"/>
        <source>Hide listed segments</source>
        <translation>Ocultar los segmentos listados</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ExportAnnotation</name>
    <message>
        <location filename="../ui/ExportAnnotation.cpp" line="55"/>
        <source>Not for diagnostic use</source>
        <translation>No apto para uso diagnóstico</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ExportDialog</name>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="26"/>
        <source>Export image</source>
        <translation>Exportar imagen</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>3D view</source>
        <translation>Vista 3D</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Axial</source>
        <translation>Axial</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Coronal</source>
        <translation>Coronal</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Sagittal</source>
        <translation>Sagital</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="35"/>
        <source>Patient and study text</source>
        <translation>Datos del paciente y del estudio</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="38"/>
        <source>&quot;Not for diagnostic use&quot; mark</source>
        <translation>Marca «No apto para uso diagnóstico»</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="45"/>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="46"/>
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="47"/>
        <source>Height</source>
        <translation>Altura</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::FrameStatusText</name>
    <message numerus="yes">
        <location filename="../ui/FrameStatusText.cpp" line="19"/>
        <source>Too many transparent layers for the GPU memory budget: %n segment(s) not drawn</source>
        <translation>
            <numerusform>Demasiadas capas transparentes para la memoria de la GPU: %n segmento no dibujado</numerusform>
            <numerusform>Demasiadas capas transparentes para la memoria de la GPU: %n segmentos no dibujados</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/FrameStatusText.cpp" line="24"/>
        <source>%n pixel(s) with more than 4096 layers: the deepest may be missing</source>
        <translation>
            <numerusform>%n píxel con más de 4096 capas: pueden faltar las más profundas</numerusform>
            <numerusform>%n píxeles con más de 4096 capas: pueden faltar las más profundas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="29"/>
        <source>Frame %1 ms (surfaces %2, resolve %3) · every mesh opaque: no fragment lists</source>
        <translation>Imagen %1 ms (superficies %2, resolución %3) · todas las mallas opacas: sin listas de fragmentos</translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="35"/>
        <source>Frame %1 ms (depth %2, lists %3, resolve %4) · %5 fragments, ≤ %6 per pixel · nodes %7/%8 MiB</source>
        <translation>Imagen %1 ms (profundidad %2, listas %3, resolución %4) · %5 fragmentos, ≤ %6 por píxel · nodos %7/%8 MiB</translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="51"/>
        <source>Refining to full quality: %1 % (showing %2 % resolution, step × %3)</source>
        <translation>Refinando hasta la calidad completa: %1 % (mostrando %2 % de resolución, paso × %3)</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::HeadsetSupport</name>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="16"/>
        <source>No OpenXR runtime is installed or running (%1). Start Monado or SteamVR with the headset connected, then open this menu again.</source>
        <translation>No hay ningún runtime de OpenXR instalado o en marcha (%1). Inicie Monado o SteamVR con el visor conectado y vuelva a abrir este menú.</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="21"/>
        <source>The OpenXR runtime cannot show OpenGL frames (%1).</source>
        <translation>El runtime de OpenXR no puede mostrar imágenes OpenGL (%1).</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="24"/>
        <source>The OpenXR runtime failed to answer (%1).</source>
        <translation>El runtime de OpenXR no responde (%1).</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="28"/>
        <source>This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).</source>
        <translation>Esta versión de Diaphane no admite OpenXR (compilada con DIAPHANE_WITH_OPENXR desactivado).</translation>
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
        <translation>Caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="103"/>
        <source>No case open</source>
        <translation>Ningún caso abierto</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="168"/>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="164"/>
        <source>Opened</source>
        <translation>Abierto</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="509"/>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="516"/>
        <source>The case has changes that are not saved. Save them first?</source>
        <translation>El caso tiene cambios sin guardar. ¿Guardarlos primero?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="208"/>
        <location filename="../ui/MainWindow.cpp" line="386"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="209"/>
        <source>&amp;Open files...</source>
        <translation>&amp;Abrir archivos...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="210"/>
        <source>Open &amp;DICOM folder...</source>
        <translation>Abrir carpeta &amp;DICOM...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="216"/>
        <source>Save case &amp;as...</source>
        <translation>Guardar caso &amp;como...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="220"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="196"/>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="88"/>
        <source>Autosave failed: %1</source>
        <translation>Error del guardado automático: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="156"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="160"/>
        <source>Render</source>
        <translation>Renderizado</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="197"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="200"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="211"/>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="215"/>
        <source>&amp;Save case</source>
        <translation>&amp;Guardar caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="217"/>
        <source>&amp;Export image...</source>
        <translation>&amp;Exportar imagen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="224"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>3D only</source>
        <translation>Solo 3D</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>2 × 2</source>
        <translation>2 × 2</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>3D with three slices</source>
        <translation>3D con tres cortes</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="238"/>
        <source>Standard &amp;views</source>
        <translation>&amp;Vistas estándar</translation>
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
        <translation>Izquierda</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="243"/>
        <source>Right</source>
        <translation>Derecha</translation>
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
        <translation>&amp;Restablecer vista 3D</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="257"/>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="261"/>
        <source>System language</source>
        <translation>Idioma del sistema</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="278"/>
        <source>&amp;Stereo</source>
        <translation>&amp;Estéreo</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="283"/>
        <source>&amp;Off</source>
        <translation>&amp;Desactivado</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="284"/>
        <source>&amp;Side by side</source>
        <translation>&amp;Lado a lado</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>&amp;Anaglyph (red-cyan)</source>
        <translation>&amp;Anaglifo (rojo-cian)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="301"/>
        <source>&amp;Headset (OpenXR)</source>
        <translation>Vis&amp;or (OpenXR)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="320"/>
        <source>Shows the case in the headset and mirrors it here</source>
        <translation>Muestra el caso en el visor y lo refleja aquí</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="330"/>
        <source>Headset session started</source>
        <translation>Sesión del visor iniciada</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="335"/>
        <source>Headset</source>
        <translation>Visor</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="340"/>
        <source>Headset session ended</source>
        <translation>Sesión del visor terminada</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="341"/>
        <source>Headset session ended: %1</source>
        <translation>Sesión del visor terminada: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="351"/>
        <source>Move ROI (headset)</source>
        <translation>Mover la ROI (visor)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="360"/>
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="361"/>
        <source>&amp;About Diaphane</source>
        <translation>&amp;Acerca de Diaphane</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="438"/>
        <source>View %1</source>
        <translation>Vista %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="439"/>
        <source>Bookmark view</source>
        <translation>Marcar vista</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="449"/>
        <source>Go to %1</source>
        <translation>Ir a %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="459"/>
        <source>Show %1</source>
        <translation>Mostrar %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="459"/>
        <source>Hide %1</source>
        <translation>Ocultar %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="471"/>
        <source>No segment under the cursor</source>
        <translation>Ningún segmento bajo el cursor</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="477"/>
        <source>Picked %1</source>
        <translation>Seleccionado %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="541"/>
        <source>Open case, volume, meshes or segmentation</source>
        <translation>Abrir caso, volumen, mallas o segmentación</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="542"/>
        <source>Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;All files (*)</source>
        <translation>Archivos compatibles (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="548"/>
        <source>Open DICOM folder</source>
        <translation>Abrir carpeta DICOM</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="562"/>
        <source>Save case</source>
        <translation>Guardar caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="563"/>
        <source>Diaphane case (*.diaphane.json)</source>
        <translation>Caso de Diaphane (*.diaphane.json)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="581"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="801"/>
        <source>Recovered changes</source>
        <translation>Cambios recuperados</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="808"/>
        <source>Recovered the unsaved changes</source>
        <translation>Se han recuperado los cambios no guardados</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="556"/>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <source>Cannot save the case</source>
        <translation>No se puede guardar el caso</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="592"/>
        <source>Export image</source>
        <translation>Exportar imagen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="592"/>
        <source>PNG image (*.png)</source>
        <translation>Imagen PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="595"/>
        <source>Cannot export the image</source>
        <translation>No se puede exportar la imagen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="618"/>
        <source>The 3D view cannot render: %1</source>
        <translation>La vista 3D no puede renderizar: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="622"/>
        <source>Cannot write %1</source>
        <translation>No se puede escribir %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="625"/>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="632"/>
        <source>The open case has changes that are not saved. Save them first?</source>
        <translation>El caso abierto tiene cambios sin guardar. ¿Guardarlos primero?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="642"/>
        <source>Loading %1...</source>
        <translation>Cargando %1...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="643"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="649"/>
        <source>Loading...</source>
        <translation>Cargando...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="665"/>
        <source>Case loaded</source>
        <translation>Caso cargado</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="666"/>
        <source>Case loaded with %n warning(s)</source>
        <translation>
            <numerusform>Caso cargado con %n advertencia</numerusform>
            <numerusform>Caso cargado con %n advertencias</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="675"/>
        <source>Loading cancelled</source>
        <translation>Carga cancelada</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="676"/>
        <source>Loading failed</source>
        <translation>La carga ha fallado</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="680"/>
        <source>Cannot open</source>
        <translation>No se puede abrir</translation>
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
        <translation>No hay archivos recientes</translation>
    </message>
    <message>
        <location filename="../ui/RecentFiles.cpp" line="63"/>
        <source>Clear the list</source>
        <translation>Borrar la lista</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderPanel</name>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="35"/>
        <source>Black</source>
        <translation>Negro</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="36"/>
        <source>Dark grey</source>
        <translation>Gris oscuro</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="37"/>
        <source>Light grey</source>
        <translation>Gris claro</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="38"/>
        <source>White</source>
        <translation>Blanco</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="47"/>
        <source>Off</source>
        <translation>Desactivado</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="49"/>
        <source>Side by side</source>
        <translation>Lado a lado</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="51"/>
        <source>Anaglyph (red-cyan)</source>
        <translation>Anaglifo (rojo-cian)</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="63"/>
        <source>Gradient shading of the volume</source>
        <translation>Sombreado por gradiente del volumen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="68"/>
        <source>Shading on</source>
        <translation>Sombreado activado</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="68"/>
        <source>Shading off</source>
        <translation>Sombreado desactivado</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="73"/>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="74"/>
        <source>Quality</source>
        <translation>Calidad</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="75"/>
        <source>Ray step</source>
        <translation>Paso del rayo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="78"/>
        <location filename="../ui/RenderPanel.cpp" line="183"/>
        <source>Background</source>
        <translation>Fondo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="79"/>
        <source>Stereo</source>
        <translation>Estéreo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="80"/>
        <source>Eye distance</source>
        <translation>Distancia entre ojos</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Meshes</source>
        <translation>Mallas</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Hybrid</source>
        <translation>Híbrido</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Volume</source>
        <translation>Volumen</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Maximum intensity</source>
        <translation>Intensidad máxima</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Depth complexity</source>
        <translation>Complejidad de profundidad</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="94"/>
        <source>Render mode</source>
        <translation>Modo de renderizado</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Fast</source>
        <translation>Rápida</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Standard</source>
        <translation>Estándar</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Fine</source>
        <translation>Fina</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Custom</source>
        <translation>Personalizada</translation>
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
        <translation>Clasificación preintegrada</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="164"/>
        <source>Other colour...</source>
        <translation>Otro color...</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="175"/>
        <source>Background colour</source>
        <translation>Color de fondo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="192"/>
        <source>Shows the 3D view as a stereo pair: side by side for a 3D screen or a viewer, as an anaglyph for red-cyan glasses</source>
        <translation>Muestra la vista 3D como par estéreo: lado a lado para una pantalla 3D o un visor, como anaglifo para gafas rojo-cian</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="198"/>
        <source>The distance between the two eyes&apos; cameras (interpupillary distance); objects at the focal point appear on the screen</source>
        <translation>La distancia entre las cámaras de los dos ojos (distancia interpupilar); los objetos en el punto focal aparecen en el plano de la pantalla</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="246"/>
        <source>Saved views: double-click to go there, edit a name to rename it</source>
        <translation>Vistas guardadas: doble clic para ir a una, edite un nombre para cambiarlo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="250"/>
        <source>Bookmark view</source>
        <translation>Marcar vista</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="253"/>
        <source>Go</source>
        <translation>Ir</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="258"/>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="280"/>
        <source>Rename bookmark</source>
        <translation>Cambiar nombre del marcador</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="287"/>
        <source>Delete bookmark</source>
        <translation>Eliminar marcador</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderView</name>
    <message>
        <location filename="../ui/RenderView.cpp" line="101"/>
        <source>The 3D view&apos;s OpenGL context was replaced; the headset session ended.</source>
        <translation>Se ha sustituido el contexto OpenGL de la vista 3D; la sesión del visor ha terminado.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="110"/>
        <source>The headset session ended because another case was opened.</source>
        <translation>La sesión del visor terminó porque se abrió otro caso.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="167"/>
        <source>View from %1</source>
        <translation>Vista estándar: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="199"/>
        <source>The 3D view needs OpenGL 4.5: %1</source>
        <translation>La vista 3D necesita OpenGL 4.5: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="226"/>
        <source>The volume cannot be shown: %1</source>
        <translation>No se puede mostrar el volumen: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="331"/>
        <source>Open a case first.</source>
        <translation>Abra primero un caso.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="338"/>
        <source>The headset session cannot start: %1</source>
        <translation>La sesión del visor no puede iniciarse: %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="406"/>
        <source>Headset view</source>
        <translation>Vista del visor</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="413"/>
        <source>This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).</source>
        <translation>Esta versión de Diaphane no admite OpenXR (compilada con DIAPHANE_WITH_OPENXR desactivado).</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="446"/>
        <source>The graphics driver reset the GPU; the 3D view was rebuilt.</source>
        <translation>El controlador gráfico reinició la GPU; la vista 3D se ha reconstruido.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="448"/>
        <source>The volume (%1 × %2 × %3) is larger than the GPU can hold; it is shown resampled to %4 × %5 × %6.</source>
        <translation>El volumen (%1 × %2 × %3) es mayor de lo que la GPU puede contener; se muestra remuestreado a %4 × %5 × %6.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="461"/>
        <source>The GPU ran out of memory for the volume texture (%1 MiB): the volume is not shown.</source>
        <translation>La GPU se quedó sin memoria para la textura del volumen (%1 MiB): el volumen no se muestra.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="466"/>
        <source>The GPU ran out of memory for the fragment lists (%1 MiB): fewer transparent layers fit.</source>
        <translation>La GPU se quedó sin memoria para las listas de fragmentos (%1 MiB): caben menos capas transparentes.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="471"/>
        <source>The GPU ran out of memory for the frame buffers (%1 MiB): the 3D view cannot be drawn at this size.</source>
        <translation>La GPU se quedó sin memoria para los búferes de imagen (%1 MiB): la vista 3D no se puede dibujar a este tamaño.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="610"/>
        <source>Rotate view</source>
        <translation>Girar la vista</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="610"/>
        <source>Pan view</source>
        <translation>Desplazar la vista</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="629"/>
        <source>Hide %1</source>
        <translation>Ocultar %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="645"/>
        <source>Zoom view</source>
        <translation>Hacer zoom en la vista</translation>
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
        <translation>Coronal</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Sagittal</source>
        <translation>Sagital</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="336"/>
        <source>W %1  L %2</source>
        <translation>A %1  N %2</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="340"/>
        <source>Slice %1 / %2 (%3 mm)</source>
        <translation>Corte %1 / %2 (%3 mm)</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="421"/>
        <source>HU %1 at (%2, %3, %4) mm</source>
        <translation>HU %1 en (%2, %3, %4) mm</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="459"/>
        <source>Window and level</source>
        <translation>Anchura y nivel de ventana</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="468"/>
        <source>Move region of interest</source>
        <translation>Mover la región de interés</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="468"/>
        <source>Resize region of interest</source>
        <translation>Cambiar el tamaño de la región de interés</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::TransferFunctionEditor</name>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="42"/>
        <source>Drag a point to move it, click to add one, right-click or Delete to remove it, double-click to change its colour.</source>
        <translation>Arrastre un punto para moverlo, haga clic para añadir uno, clic derecho o Supr para eliminarlo, doble clic para cambiar su color.</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="188"/>
        <source>Transfer function point</source>
        <translation>Punto de la función de transferencia</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="201"/>
        <source>Add transfer function point</source>
        <translation>Añadir punto a la función de transferencia</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="211"/>
        <source>Remove transfer function point</source>
        <translation>Eliminar punto de la función de transferencia</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="216"/>
        <source>Point colour</source>
        <translation>Color del punto</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="228"/>
        <source>Transfer function point colour</source>
        <translation>Color del punto de la función de transferencia</translation>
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
        <translation>Opacidad</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::VolumePanel</name>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="38"/>
        <source>Soft tissue</source>
        <translation>Partes blandas</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="39"/>
        <source>Lung</source>
        <translation>Pulmón</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="40"/>
        <source>Bone</source>
        <translation>Hueso</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="41"/>
        <source>Brain</source>
        <translation>Cerebro</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="42"/>
        <source>Liver</source>
        <translation>Hígado</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="51"/>
        <source>CT soft tissue</source>
        <translation>TC partes blandas</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="53"/>
        <source>CT bone</source>
        <translation>TC hueso</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="54"/>
        <source>CT vessels (contrast)</source>
        <translation>TC vasos (contraste)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="56"/>
        <source>CT lung</source>
        <translation>TC pulmón</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="57"/>
        <source>MR default</source>
        <translation>RM predeterminado</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="121"/>
        <source>Window</source>
        <translation>Ventana</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="124"/>
        <source>Choose...</source>
        <translation>Elegir...</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="140"/>
        <source>Window level</source>
        <translation>Nivel de ventana</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="147"/>
        <source>Window width</source>
        <translation>Anchura de ventana</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="157"/>
        <location filename="../ui/VolumePanel.cpp" line="217"/>
        <source>Preset</source>
        <translation>Preajuste</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="158"/>
        <source>Level</source>
        <translation>Nivel</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="159"/>
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="169"/>
        <source>Window preset %1</source>
        <translation>Preajuste de ventana %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="185"/>
        <source>Transfer function</source>
        <translation>Función de transferencia</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="186"/>
        <source>Colour and opacity by value</source>
        <translation>Color y opacidad según el valor</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="192"/>
        <source>Transfer function on</source>
        <translation>Función de transferencia activada</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="192"/>
        <source>Transfer function off</source>
        <translation>Función de transferencia desactivada</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="196"/>
        <source>Custom</source>
        <translation>Personalizado</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="210"/>
        <location filename="../ui/VolumePanel.cpp" line="221"/>
        <source>Greyscale opacity</source>
        <translation>Opacidad en escala de grises</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="237"/>
        <source>Transfer function preset %1</source>
        <translation>Preajuste de función de transferencia %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="264"/>
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="270"/>
        <location filename="../ui/VolumePanel.cpp" line="291"/>
        <source>Hue</source>
        <translation>Tono</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="274"/>
        <location filename="../ui/VolumePanel.cpp" line="292"/>
        <source>Saturation</source>
        <translation>Saturación</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="277"/>
        <location filename="../ui/VolumePanel.cpp" line="293"/>
        <source>Brightness</source>
        <translation>Brillo</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="280"/>
        <location filename="../ui/VolumePanel.cpp" line="294"/>
        <source>Contrast</source>
        <translation>Contraste</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="282"/>
        <location filename="../ui/VolumePanel.cpp" line="288"/>
        <source>Reset colour</source>
        <translation>Restablecer color</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="312"/>
        <source>Region of interest</source>
        <translation>Región de interés</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="313"/>
        <source>Clip to the region</source>
        <translation>Recortar a la región</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="319"/>
        <source>ROI on</source>
        <translation>ROI activada</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="319"/>
        <source>ROI off</source>
        <translation>ROI desactivada</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="323"/>
        <source>Box</source>
        <translation>Caja</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="323"/>
        <source>Sphere</source>
        <translation>Esfera</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="328"/>
        <source>ROI shape</source>
        <translation>Forma de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="330"/>
        <source>Clip meshes too</source>
        <translation>Recortar también las mallas</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="336"/>
        <source>ROI mesh clipping</source>
        <translation>Recorte de mallas por la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="341"/>
        <source>Shape</source>
        <translation>Forma</translation>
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
        <translation>Centro (mm)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Size (mm)</source>
        <translation>Tamaño (mm)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Rotation (°)</source>
        <translation>Rotación (°)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="399"/>
        <source>ROI centre</source>
        <translation>Centro de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="403"/>
        <source>ROI size</source>
        <translation>Tamaño de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="407"/>
        <source>ROI rotation</source>
        <translation>Rotación de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="423"/>
        <source>Fit to segment</source>
        <translation>Ajustar al segmento</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="439"/>
        <source>Segment %1</source>
        <translation>Segmento %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="463"/>
        <source>Fit ROI to segment</source>
        <translation>Ajustar la ROI al segmento</translation>
    </message>
</context>
</TS>
