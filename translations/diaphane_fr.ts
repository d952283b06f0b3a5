<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>Diagnostic</name>
    <message>
        <location filename="../ui/DiagnosticText.cpp" line="12"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CasePanel</name>
    <message>
        <location filename="../ui/CasePanel.cpp" line="23"/>
        <source>Field</source>
        <translation>Champ</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="23"/>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="27"/>
        <source>Filter segments</source>
        <translation>Filtrer les segments</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="31"/>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="31"/>
        <source>Triangles</source>
        <translation>Triangles</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="56"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="57"/>
        <source>Patient ID</source>
        <translation>ID patient</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="58"/>
        <source>Study</source>
        <translation>Examen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="59"/>
        <source>Study date</source>
        <translation>Date de l&apos;examen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="60"/>
        <source>Series</source>
        <translation>Série</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="61"/>
        <source>Modality</source>
        <translation>Modalité</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="62"/>
        <source>Manufacturer</source>
        <translation>Fabricant</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="63"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="66"/>
        <source>Dimensions</source>
        <translation>Dimensions</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="67"/>
        <source>Spacing (mm)</source>
        <translation>Espacement (mm)</translation>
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
        <translation>Cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="43"/>
        <source>No case open</source>
        <translation>Aucun cas ouvert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="59"/>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="63"/>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="67"/>
        <source>Opened</source>
        <translation>Ouvert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="95"/>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="95"/>
        <source>The case has changes that are not saved. Save them first?</source>
        <translation>Le cas a des modifications non enregistrées. Les enregistrer d’abord ?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="112"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="113"/>
        <source>&amp;Open files...</source>
        <translation>&amp;Ouvrir des fichiers...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="114"/>
        <source>Open &amp;DICOM folder...</source>
        <translation>Ouvrir un dossier &amp;DICOM...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="115"/>
        <source>Save case &amp;as...</source>
        <translation>Enregistrer le cas &amp;sous...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="117"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="118"/>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="119"/>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="122"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="129"/>
        <source>Open case, volume, meshes or segmentation</source>
        <translation>Ouvrir un cas, un volume, des maillages ou une segmentation</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="130"/>
        <source>Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;All files (*)</source>
        <translation>Fichiers pris en charge (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="136"/>
        <source>Open DICOM folder</source>
        <translation>Ouvrir un dossier DICOM</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="142"/>
        <source>Save case</source>
        <translation>Enregistrer le cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="143"/>
        <source>Diaphane case (*.diaphane.json)</source>
        <translation>Cas Diaphane (*.diaphane.json)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="148"/>
        <source>Saved %1</source>
        <translation>Enregistré : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="150"/>
        <source>Cannot save the case</source>
        <translation>Impossible d&apos;enregistrer le cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="162"/>
        <source>Loading %1...</source>
        <translation>Chargement de %1...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="163"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="169"/>
        <source>Loading...</source>
        <translation>Chargement...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="179"/>
        <source>Case loaded</source>
        <translation>Cas chargé</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="180"/>
        <source>Case loaded with %n warning(s)</source>
        <translation>
            <numerusform>Cas chargé avec %n avertissement</numerusform>
            <numerusform>Cas chargé avec %n avertissements</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="189"/>
        <source>Loading cancelled</source>
        <translation>Chargement annulé</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="190"/>
        <source>Loading failed</source>
        <translation>Échec du chargement</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="192"/>
        <source>Cannot open</source>
        <translation>Impossible d&apos;ouvrir</translation>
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
            <numerusform>Trop de couches transparentes pour le budget mémoire du GPU : %n segment non dessiné</numerusform>
            <numerusform>Trop de couches transparentes pour le budget mémoire du GPU : %n segments non dessinés</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="231"/>
        <source>%n pixel(s) with more than 4096 layers: the deepest may be missing</source>
        <translation>
            <numerusform>%n pixel avec plus de 4096 couches : les plus profondes peuvent manquer</numerusform>
            <numerusform>%n pixels avec plus de 4096 couches : les plus profondes peuvent manquer</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="235"/>
        <source>%1 fragments, up to %2 per pixel, %3 ms</source>
        <translation>%1 fragments, jusqu’à %2 par pixel, %3 ms</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderView</name>
    <message>
        <location filename="../ui/RenderView.cpp" line="73"/>
        <source>The 3D view needs OpenGL 4.5: %1</source>
        <translation>La vue 3D nécessite OpenGL 4.5 : %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="81"/>
        <source>The volume cannot be shown: %1</source>
        <translation>Le volume ne peut pas être affiché : %1</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::SliceView</name>
    <message>
        <location filename="../ui/SliceView.cpp" line="79"/>
        <source>Slice %1 / %2</source>
        <translation>Coupe %1 / %2</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ViewControlsPanel</name>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="22"/>
        <source>Soft tissue</source>
        <translation>Tissus mous</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="23"/>
        <source>Lung</source>
        <translation>Poumon</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="24"/>
        <source>Bone</source>
        <translation>Os</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="25"/>
        <source>Brain</source>
        <translation>Cerveau</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="26"/>
        <source>Liver</source>
        <translation>Foie</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="53"/>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="54"/>
        <source>Window preset</source>
        <translation>Fenêtre prédéfinie</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="58"/>
        <source>Level</source>
        <translation>Niveau</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="62"/>
        <source>Width</source>
        <translation>Largeur</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Meshes</source>
        <translation>Maillages</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Hybrid</source>
        <translation>Hybride</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Volume</source>
        <translation>Volume</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Maximum intensity</source>
        <translation>Intensité maximale</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="68"/>
        <source>Depth complexity</source>
        <translation>Complexité de profondeur</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="72"/>
        <source>Render mode</source>
        <translation>Mode de rendu</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="79"/>
        <source>Choose...</source>
        <translation>Choisir…</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="94"/>
        <source>Window level</source>
        <translation>Niveau de fenêtre</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="100"/>
        <source>Window width</source>
        <translation>Largeur de fenêtre</translation>
    </message>
    <message>
        <location filename="../ui/ViewControlsPanel.cpp" line="113"/>
        <source>Window preset %1</source>
        <translation>Fenêtre prédéfinie %1</translation>
    </message>
</context>
</TS>
