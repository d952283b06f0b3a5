<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>Diagnostic</name>
    <message>
        <location filename="../ui/DiagnosticText.cpp" line="13"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="76"/>
        <source>file not found</source>
        <translation>fichier introuvable</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="78"/>
        <source>cannot read: {reason}</source>
        <translation>lecture impossible : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="80"/>
        <source>unknown file format</source>
        <translation>format de fichier inconnu</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="82"/>
        <source>truncated: {what} needs {expected}, the file has {actual}</source>
        <translation>tronqué : {what} nécessite {expected}, le fichier contient {actual}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="85"/>
        <source>malformed: {reason}</source>
        <translation>mal formé : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="87"/>
        <source>{what} needs {size}, over the limit of {limit}</source>
        <translation>{what} nécessite {size}, au-delà de la limite de {limit}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="90"/>
        <source>size mismatch: {reason}</source>
        <translation>taille incohérente : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="92"/>
        <source>unsupported transfer syntax {uid} ({name})</source>
        <translation>syntaxe de transfert non prise en charge {uid} ({name})</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="94"/>
        <source>unsupported pixel data: {reason}</source>
        <translation>données de pixels non prises en charge : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="96"/>
        <source>cannot decode pixel data: {reason}</source>
        <translation>impossible de décoder les données de pixels : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="98"/>
        <source>decompression stopped: {reason}</source>
        <translation>décompression interrompue : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="100"/>
        <source>no image series found</source>
        <translation>aucune série d&apos;images trouvée</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="102"/>
        <source>series {series} is not among the {count} series found</source>
        <translation>la série {series} ne figure pas parmi les {count} séries trouvées</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="105"/>
        <source>duplicate slice position at {position} mm along the normal</source>
        <translation>position de coupe en double à {position} mm le long de la normale</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="108"/>
        <source>slice spacing varies from {min} to {max} mm; slices are placed at their true positions</source>
        <translation>l&apos;espacement des coupes varie de {min} à {max} mm ; les coupes sont placées à leur position réelle</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="112"/>
        <source>{count} slice(s) appear to be missing near {position} mm</source>
        <translation>{count} coupe(s) semble(nt) manquer vers {position} mm</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="115"/>
        <source>gantry tilt of {degrees} degrees; the sheared geometry is kept</source>
        <translation>inclinaison du gantry de {degrees} degrés ; la géométrie cisaillée est conservée</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="118"/>
        <source>series split by geometry: {reason}</source>
        <translation>série scindée selon la géométrie : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="120"/>
        <source>file skipped: {reason}</source>
        <translation>fichier ignoré : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="122"/>
        <source>{count} voxel value(s) outside the int16 range were clamped</source>
        <translation>{count} valeur(s) de voxel hors de la plage int16 écrêtée(s)</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="125"/>
        <source>DICOMDIR unusable, folder scanned instead: {reason}</source>
        <translation>DICOMDIR inutilisable, le dossier a été parcouru à la place : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="128"/>
        <source>character set: {reason}</source>
        <translation>jeu de caractères : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="130"/>
        <source>{count} series found; using {chosen}</source>
        <translation>{count} séries trouvées ; utilisation de {chosen}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="132"/>
        <source>geometry mismatch: {reason}</source>
        <translation>géométrie incohérente : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="134"/>
        <source>mesh has no triangles</source>
        <translation>le maillage ne contient aucun triangle</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="136"/>
        <source>normals were missing and have been computed</source>
        <translation>les normales manquaient et ont été calculées</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="138"/>
        <source>coordinates: {reason}</source>
        <translation>coordonnées : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="139"/>
        <source>units: {reason}</source>
        <translation>unités : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="141"/>
        <source>segment &apos;{name}&apos; is empty</source>
        <translation>le segment « {name} » est vide</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="143"/>
        <source>invalid case file: {reason}</source>
        <translation>fichier de cas non valide : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="145"/>
        <source>the folder holds {count} case files ({files}); open one of them</source>
        <translation>le dossier contient {count} fichiers de cas ({files}) ; ouvrez-en un</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="148"/>
        <source>cannot write: {reason}</source>
        <translation>écriture impossible : {reason}</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="149"/>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <location filename="../core/model/Diagnostic.cpp" line="151"/>
        <source>problem</source>
        <translation>problème</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message numerus="yes">
        <location filename="../ui/RecentFiles.cpp" line="18"/>
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 et %n autre</numerusform>
            <numerusform>%1 et %n autres</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RecoveryPrompt</name>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="16"/>
        <source>Recover unsaved changes</source>
        <translation>Récupérer les modifications non enregistrées</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="17"/>
        <source>Diaphane did not quit normally. Changes to &quot;%1&quot; that were not saved were kept automatically (%2). Restore them?</source>
        <translation>Diaphane ne s&apos;est pas fermé normalement. Les modifications non enregistrées de « %1 » ont été conservées automatiquement (%2). Les restaurer ?</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="22"/>
        <source>Restoring opens them as unsaved changes; your case file stays as it is until you save.</source>
        <translation>La restauration les ouvre comme modifications non enregistrées ; votre fichier de cas reste inchangé jusqu&apos;à ce que vous enregistriez.</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="24"/>
        <source>Restore</source>
        <translation>Restaurer</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="26"/>
        <source>Discard</source>
        <translation>Abandonner</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="36"/>
        <source>Cannot recover unsaved changes</source>
        <translation>Impossible de récupérer les modifications non enregistrées</translation>
    </message>
    <message>
        <location filename="../ui/RecoveryPrompt.cpp" line="37"/>
        <source>The changes kept from a session that did not quit normally cannot be restored: %1
The file was moved to %2.</source>
        <translation>Les modifications conservées d&apos;une session qui ne s&apos;est pas fermée normalement ne peuvent pas être restaurées : %1
Le fichier a été déplacé vers %2.</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::AboutBox</name>
    <message>
        <location filename="../ui/AboutBox.cpp" line="17"/>
        <source>A workstation to review a CT or MR volume with the 3D models of the patient&apos;s tissues.</source>
        <translation>Une station de travail pour examiner un volume TDM ou IRM avec les modèles 3D des tissus du patient.</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="19"/>
        <source>Not for diagnostic use.</source>
        <translation>Ne pas utiliser à des fins de diagnostic.</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="20"/>
        <source>Libraries:</source>
        <translation>Bibliothèques :</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="22"/>
        <source>OpenGL:</source>
        <translation>OpenGL :</translation>
    </message>
    <message>
        <location filename="../ui/AboutBox.cpp" line="27"/>
        <source>About Diaphane</source>
        <translation>À propos de Diaphane</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CaseAutosave</name>
    <message>
        <location filename="../ui/CaseAutosave.cpp" line="92"/>
        <source>No folder for autosaves at %1</source>
        <translation>Aucun dossier pour les enregistrements automatiques dans %1</translation>
    </message>
    <message>
        <location filename="../ui/CaseAutosave.cpp" line="97"/>
        <source>Cannot lock %1</source>
        <translation>Impossible de verrouiller %1</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::CasePanel</name>
    <message>
        <location filename="../ui/CasePanel.cpp" line="42"/>
        <source>Field</source>
        <translation>Champ</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="42"/>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="72"/>
        <source>Filter segments</source>
        <translation>Filtrer les segments</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Triangles</source>
        <translation>Triangles</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="46"/>
        <source>Opacity</source>
        <translation>Opacité</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="75"/>
        <source>Show</source>
        <translation>Afficher</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="77"/>
        <source>Show every segment in the list</source>
        <translation>Afficher tous les segments de la liste</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="79"/>
        <source>Hide</source>
        <translation>Masquer</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="81"/>
        <source>Hide every segment in the list</source>
        <translation>Masquer tous les segments de la liste</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="114"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="115"/>
        <source>Patient ID</source>
        <translation>ID patient</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="116"/>
        <source>Study</source>
        <translation>Examen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="117"/>
        <source>Study date</source>
        <translation>Date de l&apos;examen</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="118"/>
        <source>Series</source>
        <translation>Série</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="119"/>
        <source>Modality</source>
        <translation>Modalité</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="120"/>
        <source>Manufacturer</source>
        <translation>Fabricant</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="121"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="124"/>
        <source>Dimensions</source>
        <translation>Dimensions</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="126"/>
        <source>Spacing (mm)</source>
        <translation>Espacement (mm)</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="156"/>
        <source>Choose the colour of %1</source>
        <translation>Choisir la couleur de %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="165"/>
        <location filename="../ui/CasePanel.cpp" line="172"/>
        <source>Opacity of %1</source>
        <translation>Opacité de %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="202"/>
        <source>%1 of %2 shown</source>
        <translation>%1 affiché(s) sur %2</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="215"/>
        <source>Show %1</source>
        <translation>Afficher %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="215"/>
        <source>Hide %1</source>
        <translation>Masquer %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="223"/>
        <location filename="../ui/CasePanel.cpp" line="232"/>
        <source>Colour of %1</source>
        <translation>Couleur de %1</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="246"/>
        <source>Show listed segments</source>
        <translation>Afficher les segments listés</translation>
    </message>
    <message>
        <location filename="../ui/CasePanel.cpp" line="246"/>
        <source>Hide listed segments</source>
        <translation>Masquer les segments listés</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ExportAnnotation</name>
    <message>
        <location filename="../ui/ExportAnnotation.cpp" line="55"/>
        <source>Not for diagnostic use</source>
        <translation>Ne pas utiliser à des fins de diagnostic</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::ExportDialog</name>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="26"/>
        <source>Export image</source>
        <translation>Exporter l&apos;image</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>3D view</source>
        <translation>Vue 3D</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Axial</source>
        <translation>Axiale</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Coronal</source>
        <translation>Coronale</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="29"/>
        <source>Sagittal</source>
        <translation>Sagittale</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="35"/>
        <source>Patient and study text</source>
        <translation>Informations patient et examen</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="38"/>
        <source>&quot;Not for diagnostic use&quot; mark</source>
        <translation>Mention « Ne pas utiliser à des fins de diagnostic »</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="45"/>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="46"/>
        <source>Width</source>
        <translation>Largeur</translation>
    </message>
    <message>
        <location filename="../ui/ExportDialog.cpp" line="47"/>
        <source>Height</source>
        <translation>Hauteur</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::FrameStatusText</name>
    <message numerus="yes">
        <location filename="../ui/FrameStatusText.cpp" line="19"/>
        <source>Too many transparent layers for the GPU memory budget: %n segment(s) not drawn</source>
        <translation>
            <numerusform>Trop de couches transparentes pour le budget mémoire du GPU : %n segment non dessiné</numerusform>
            <numerusform>Trop de couches transparentes pour le budget mémoire du GPU : %n segments non dessinés</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/FrameStatusText.cpp" line="24"/>
        <source>%n pixel(s) with more than 4096 layers: the deepest may be missing</source>
        <translation>
            <numerusform>%n pixel avec plus de 4096 couches : les plus profondes peuvent manquer</numerusform>
            <numerusform>%n pixels avec plus de 4096 couches : les plus profondes peuvent manquer</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="29"/>
        <source>Frame %1 ms (surfaces %2, resolve %3) · every mesh opaque: no fragment lists</source>
        <translation>Image %1 ms (surfaces %2, résolution %3) · tous les maillages opaques : pas de listes de fragments</translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="35"/>
        <source>Frame %1 ms (depth %2, lists %3, resolve %4) · %5 fragments, ≤ %6 per pixel · nodes %7/%8 MiB</source>
        <translation>Image %1 ms (profondeur %2, listes %3, résolution %4) · %5 fragments, ≤ %6 par pixel · nœuds %7/%8 Mio</translation>
    </message>
    <message>
        <location filename="../ui/FrameStatusText.cpp" line="51"/>
        <source>Refining to full quality: %1 % (showing %2 % resolution, step × %3)</source>
        <translation>Affinage jusqu’à la qualité complète : %1 % (affichage à %2 % de la résolution, pas × %3)</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::HeadsetSupport</name>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="16"/>
        <source>No OpenXR runtime is installed or running (%1). Start Monado or SteamVR with the headset connected, then open this menu again.</source>
        <translation>Aucun runtime OpenXR n&apos;est installé ou lancé (%1). Lancez Monado ou SteamVR avec le casque branché, puis rouvrez ce menu.</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="21"/>
        <source>The OpenXR runtime cannot show OpenGL frames (%1).</source>
        <translation>Le runtime OpenXR ne peut pas afficher d&apos;images OpenGL (%1).</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="24"/>
        <source>The OpenXR runtime failed to answer (%1).</source>
        <translation>Le runtime OpenXR ne répond pas (%1).</translation>
    </message>
    <message>
        <location filename="../ui/HeadsetSupport.cpp" line="28"/>
        <source>This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).</source>
        <translation>Cette version de Diaphane n&apos;a pas de prise en charge d&apos;OpenXR (compilée avec DIAPHANE_WITH_OPENXR désactivé).</translation>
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
        <translation>Cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="103"/>
        <source>No case open</source>
        <translation>Aucun cas ouvert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="168"/>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="164"/>
        <source>Opened</source>
        <translation>Ouvert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="509"/>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="516"/>
        <source>The case has changes that are not saved. Save them first?</source>
        <translation>Le cas a des modifications non enregistrées. Les enregistrer d’abord ?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="208"/>
        <location filename="../ui/MainWindow.cpp" line="386"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="209"/>
        <source>&amp;Open files...</source>
        <translation>&amp;Ouvrir des fichiers...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="210"/>
        <source>Open &amp;DICOM folder...</source>
        <translation>Ouvrir un dossier &amp;DICOM...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="216"/>
        <source>Save case &amp;as...</source>
        <translation>Enregistrer le cas &amp;sous...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="220"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="196"/>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="88"/>
        <source>Autosave failed: %1</source>
        <translation>Échec de l&apos;enregistrement automatique : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="156"/>
        <source>Volume</source>
        <translation>Volume</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="160"/>
        <source>Render</source>
        <translation>Rendu</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="197"/>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="200"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="211"/>
        <source>Open &amp;recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="215"/>
        <source>&amp;Save case</source>
        <translation>&amp;Enregistrer le cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="217"/>
        <source>&amp;Export image...</source>
        <translation>E&amp;xporter l&apos;image...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="224"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>3D only</source>
        <translation>3D uniquement</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>2 × 2</source>
        <translation>2 × 2</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="227"/>
        <source>3D with three slices</source>
        <translation>3D avec trois coupes</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="238"/>
        <source>Standard &amp;views</source>
        <translation>&amp;Vues standard</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="240"/>
        <location filename="../ui/MainWindow.cpp" line="251"/>
        <source>Anterior</source>
        <translation>Antérieure</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="241"/>
        <source>Posterior</source>
        <translation>Postérieure</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="242"/>
        <source>Left</source>
        <translation>Gauche</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="243"/>
        <source>Right</source>
        <translation>Droite</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="244"/>
        <source>Superior</source>
        <translation>Supérieure</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="245"/>
        <source>Inferior</source>
        <translation>Inférieure</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="250"/>
        <source>&amp;Reset 3D view</source>
        <translation>&amp;Réinitialiser la vue 3D</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="257"/>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="261"/>
        <source>System language</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="278"/>
        <source>&amp;Stereo</source>
        <translation>&amp;Stéréo</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="283"/>
        <source>&amp;Off</source>
        <translation>&amp;Désactivée</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="284"/>
        <source>&amp;Side by side</source>
        <translation>&amp;Côte à côte</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>&amp;Anaglyph (red-cyan)</source>
        <translation>&amp;Anaglyphe (rouge-cyan)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="301"/>
        <source>&amp;Headset (OpenXR)</source>
        <translation>&amp;Casque (OpenXR)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="320"/>
        <source>Shows the case in the headset and mirrors it here</source>
        <translation>Affiche le cas dans le casque et le reflète ici</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="330"/>
        <source>Headset session started</source>
        <translation>Session du casque démarrée</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="335"/>
        <source>Headset</source>
        <translation>Casque</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="340"/>
        <source>Headset session ended</source>
        <translation>Session du casque terminée</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="341"/>
        <source>Headset session ended: %1</source>
        <translation>Session du casque terminée : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="351"/>
        <source>Move ROI (headset)</source>
        <translation>Déplacer la ROI (casque)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="360"/>
        <source>&amp;Help</source>
        <translation>Ai&amp;de</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="361"/>
        <source>&amp;About Diaphane</source>
        <translation>À &amp;propos de Diaphane</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="438"/>
        <source>View %1</source>
        <translation>Vue %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="439"/>
        <source>Bookmark view</source>
        <translation>Mémoriser la vue</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="449"/>
        <source>Go to %1</source>
        <translation>Aller à %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="459"/>
        <source>Show %1</source>
        <translation>Afficher %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="459"/>
        <source>Hide %1</source>
        <translation>Masquer %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="471"/>
        <source>No segment under the cursor</source>
        <translation>Aucun segment sous le curseur</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="477"/>
        <source>Picked %1</source>
        <translation>Sélectionné : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="541"/>
        <source>Open case, volume, meshes or segmentation</source>
        <translation>Ouvrir un cas, un volume, des maillages ou une segmentation</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="542"/>
        <source>Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;All files (*)</source>
        <translation>Fichiers pris en charge (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply *.vtk *.vtp *.obj *.gltf *.glb);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="548"/>
        <source>Open DICOM folder</source>
        <translation>Ouvrir un dossier DICOM</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="562"/>
        <source>Save case</source>
        <translation>Enregistrer le cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="563"/>
        <source>Diaphane case (*.diaphane.json)</source>
        <translation>Cas Diaphane (*.diaphane.json)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="581"/>
        <source>Saved %1</source>
        <translation>Enregistré : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="801"/>
        <source>Recovered changes</source>
        <translation>Modifications récupérées</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="808"/>
        <source>Recovered the unsaved changes</source>
        <translation>Les modifications non enregistrées ont été récupérées</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="556"/>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <source>Cannot save the case</source>
        <translation>Impossible d&apos;enregistrer le cas</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="592"/>
        <source>Export image</source>
        <translation>Exporter l&apos;image</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="592"/>
        <source>PNG image (*.png)</source>
        <translation>Image PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="595"/>
        <source>Cannot export the image</source>
        <translation>Impossible d&apos;exporter l&apos;image</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="618"/>
        <source>The 3D view cannot render: %1</source>
        <translation>La vue 3D ne peut pas effectuer le rendu : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="622"/>
        <source>Cannot write %1</source>
        <translation>Impossible d&apos;écrire %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="625"/>
        <source>Exported %1</source>
        <translation>Exporté : %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="632"/>
        <source>The open case has changes that are not saved. Save them first?</source>
        <translation>Le cas ouvert a des modifications non enregistrées. Les enregistrer d’abord ?</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="642"/>
        <source>Loading %1...</source>
        <translation>Chargement de %1...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="643"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="649"/>
        <source>Loading...</source>
        <translation>Chargement...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="665"/>
        <source>Case loaded</source>
        <translation>Cas chargé</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="666"/>
        <source>Case loaded with %n warning(s)</source>
        <translation>
            <numerusform>Cas chargé avec %n avertissement</numerusform>
            <numerusform>Cas chargé avec %n avertissements</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="675"/>
        <source>Loading cancelled</source>
        <translation>Chargement annulé</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="676"/>
        <source>Loading failed</source>
        <translation>Échec du chargement</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="680"/>
        <source>Cannot open</source>
        <translation>Impossible d&apos;ouvrir</translation>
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
        <translation>Aucun fichier récent</translation>
    </message>
    <message>
        <location filename="../ui/RecentFiles.cpp" line="63"/>
        <source>Clear the list</source>
        <translation>Effacer la liste</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderPanel</name>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="35"/>
        <source>Black</source>
        <translation>Noir</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="36"/>
        <source>Dark grey</source>
        <translation>Gris foncé</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="37"/>
        <source>Light grey</source>
        <translation>Gris clair</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="38"/>
        <source>White</source>
        <translation>Blanc</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="47"/>
        <source>Off</source>
        <translation>Désactivée</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="49"/>
        <source>Side by side</source>
        <translation>Côte à côte</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="51"/>
        <source>Anaglyph (red-cyan)</source>
        <translation>Anaglyphe (rouge-cyan)</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="63"/>
        <source>Gradient shading of the volume</source>
        <translation>Ombrage par gradient du volume</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="68"/>
        <source>Shading on</source>
        <translation>Ombrage activé</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="68"/>
        <source>Shading off</source>
        <translation>Ombrage désactivé</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="73"/>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="74"/>
        <source>Quality</source>
        <translation>Qualité</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="75"/>
        <source>Ray step</source>
        <translation>Pas d&apos;échantillonnage</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="78"/>
        <location filename="../ui/RenderPanel.cpp" line="183"/>
        <source>Background</source>
        <translation>Arrière-plan</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="79"/>
        <source>Stereo</source>
        <translation>Stéréo</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="80"/>
        <source>Eye distance</source>
        <translation>Écart des yeux</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Meshes</source>
        <translation>Maillages</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Hybrid</source>
        <translation>Hybride</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Volume</source>
        <translation>Volume</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Maximum intensity</source>
        <translation>Intensité maximale</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="90"/>
        <source>Depth complexity</source>
        <translation>Complexité de profondeur</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="94"/>
        <source>Render mode</source>
        <translation>Mode de rendu</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Fast</source>
        <translation>Rapide</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Standard</source>
        <translation>Standard</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Fine</source>
        <translation>Fine</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="102"/>
        <source>Custom</source>
        <translation>Personnalisée</translation>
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
        <translation>Classification pré-intégrée</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="164"/>
        <source>Other colour...</source>
        <translation>Autre couleur...</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="175"/>
        <source>Background colour</source>
        <translation>Couleur d&apos;arrière-plan</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="192"/>
        <source>Shows the 3D view as a stereo pair: side by side for a 3D screen or a viewer, as an anaglyph for red-cyan glasses</source>
        <translation>Affiche la vue 3D en paire stéréo : côte à côte pour un écran 3D ou une visionneuse, en anaglyphe pour des lunettes rouge-cyan</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="198"/>
        <source>The distance between the two eyes&apos; cameras (interpupillary distance); objects at the focal point appear on the screen</source>
        <translation>La distance entre les caméras des deux yeux (distance interpupillaire) ; les objets au point focal apparaissent dans le plan de l&apos;écran</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="246"/>
        <source>Saved views: double-click to go there, edit a name to rename it</source>
        <translation>Vues enregistrées : double-cliquez pour y aller, modifiez un nom pour la renommer</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="250"/>
        <source>Bookmark view</source>
        <translation>Mémoriser la vue</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="253"/>
        <source>Go</source>
        <translation>Aller</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="258"/>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="280"/>
        <source>Rename bookmark</source>
        <translation>Renommer le signet</translation>
    </message>
    <message>
        <location filename="../ui/RenderPanel.cpp" line="287"/>
        <source>Delete bookmark</source>
        <translation>Supprimer le signet</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::RenderView</name>
    <message>
        <location filename="../ui/RenderView.cpp" line="101"/>
        <source>The 3D view&apos;s OpenGL context was replaced; the headset session ended.</source>
        <translation>Le contexte OpenGL de la vue 3D a été remplacé ; la session du casque est terminée.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="110"/>
        <source>The headset session ended because another case was opened.</source>
        <translation>La session du casque s&apos;est terminée car un autre cas a été ouvert.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="167"/>
        <source>View from %1</source>
        <translation>Vue standard : %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="199"/>
        <source>The 3D view needs OpenGL 4.5: %1</source>
        <translation>La vue 3D nécessite OpenGL 4.5 : %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="226"/>
        <source>The volume cannot be shown: %1</source>
        <translation>Le volume ne peut pas être affiché : %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="331"/>
        <source>Open a case first.</source>
        <translation>Ouvrez d&apos;abord un cas.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="338"/>
        <source>The headset session cannot start: %1</source>
        <translation>La session du casque ne peut pas démarrer : %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="406"/>
        <source>Headset view</source>
        <translation>Vue du casque</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="413"/>
        <source>This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).</source>
        <translation>Cette version de Diaphane n&apos;a pas de prise en charge d&apos;OpenXR (compilée avec DIAPHANE_WITH_OPENXR désactivé).</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="446"/>
        <source>The graphics driver reset the GPU; the 3D view was rebuilt.</source>
        <translation>Le pilote graphique a réinitialisé le GPU ; la vue 3D a été reconstruite.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="448"/>
        <source>The volume (%1 × %2 × %3) is larger than the GPU can hold; it is shown resampled to %4 × %5 × %6.</source>
        <translation>Le volume (%1 × %2 × %3) dépasse ce que le GPU peut contenir ; il est affiché rééchantillonné en %4 × %5 × %6.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="461"/>
        <source>The GPU ran out of memory for the volume texture (%1 MiB): the volume is not shown.</source>
        <translation>Mémoire GPU insuffisante pour la texture du volume (%1 Mio) : le volume n&apos;est pas affiché.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="466"/>
        <source>The GPU ran out of memory for the fragment lists (%1 MiB): fewer transparent layers fit.</source>
        <translation>Mémoire GPU insuffisante pour les listes de fragments (%1 Mio) : moins de couches transparentes tiennent.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="471"/>
        <source>The GPU ran out of memory for the frame buffers (%1 MiB): the 3D view cannot be drawn at this size.</source>
        <translation>Mémoire GPU insuffisante pour les tampons d&apos;image (%1 Mio) : la vue 3D ne peut pas être dessinée à cette taille.</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="610"/>
        <source>Rotate view</source>
        <translation>Faire pivoter la vue</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="610"/>
        <source>Pan view</source>
        <translation>Déplacer la vue</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="629"/>
        <source>Hide %1</source>
        <translation>Masquer %1</translation>
    </message>
    <message>
        <location filename="../ui/RenderView.cpp" line="645"/>
        <source>Zoom view</source>
        <translation>Zoomer la vue</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::SliceView</name>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Axial</source>
        <translation>Axiale</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Coronal</source>
        <translation>Coronale</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="330"/>
        <source>Sagittal</source>
        <translation>Sagittale</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="336"/>
        <source>W %1  L %2</source>
        <translation>L %1  N %2</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="340"/>
        <source>Slice %1 / %2 (%3 mm)</source>
        <translation>Coupe %1 / %2 (%3 mm)</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="421"/>
        <source>HU %1 at (%2, %3, %4) mm</source>
        <translation>HU %1 à (%2, %3, %4) mm</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="459"/>
        <source>Window and level</source>
        <translation>Largeur et niveau de fenêtre</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="468"/>
        <source>Move region of interest</source>
        <translation>Déplacer la région d&apos;intérêt</translation>
    </message>
    <message>
        <location filename="../ui/SliceView.cpp" line="468"/>
        <source>Resize region of interest</source>
        <translation>Redimensionner la région d&apos;intérêt</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::TransferFunctionEditor</name>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="42"/>
        <source>Drag a point to move it, click to add one, right-click or Delete to remove it, double-click to change its colour.</source>
        <translation>Faites glisser un point pour le déplacer, cliquez pour en ajouter un, clic droit ou Suppr pour le supprimer, double-clic pour changer sa couleur.</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="188"/>
        <source>Transfer function point</source>
        <translation>Point de la fonction de transfert</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="201"/>
        <source>Add transfer function point</source>
        <translation>Ajouter un point à la fonction de transfert</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="211"/>
        <source>Remove transfer function point</source>
        <translation>Supprimer un point de la fonction de transfert</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="216"/>
        <source>Point colour</source>
        <translation>Couleur du point</translation>
    </message>
    <message>
        <location filename="../ui/TransferFunctionEditor.cpp" line="228"/>
        <source>Transfer function point colour</source>
        <translation>Couleur du point de la fonction de transfert</translation>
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
        <translation>Opacité</translation>
    </message>
</context>
<context>
    <name>diaphane::ui::VolumePanel</name>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="38"/>
        <source>Soft tissue</source>
        <translation>Tissus mous</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="39"/>
        <source>Lung</source>
        <translation>Poumon</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="40"/>
        <source>Bone</source>
        <translation>Os</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="41"/>
        <source>Brain</source>
        <translation>Cerveau</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="42"/>
        <source>Liver</source>
        <translation>Foie</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="51"/>
        <source>CT soft tissue</source>
        <translation>TDM tissus mous</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="53"/>
        <source>CT bone</source>
        <translation>TDM os</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="54"/>
        <source>CT vessels (contrast)</source>
        <translation>TDM vaisseaux (produit de contraste)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="56"/>
        <source>CT lung</source>
        <translation>TDM poumon</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="57"/>
        <source>MR default</source>
        <translation>IRM par défaut</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="121"/>
        <source>Window</source>
        <translation>Fenêtre</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="124"/>
        <source>Choose...</source>
        <translation>Choisir...</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="140"/>
        <source>Window level</source>
        <translation>Niveau de fenêtre</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="147"/>
        <source>Window width</source>
        <translation>Largeur de fenêtre</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="157"/>
        <location filename="../ui/VolumePanel.cpp" line="217"/>
        <source>Preset</source>
        <translation>Préréglage</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="158"/>
        <source>Level</source>
        <translation>Niveau</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="159"/>
        <source>Width</source>
        <translation>Largeur</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="169"/>
        <source>Window preset %1</source>
        <translation>Préréglage de fenêtre %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="185"/>
        <source>Transfer function</source>
        <translation>Fonction de transfert</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="186"/>
        <source>Colour and opacity by value</source>
        <translation>Couleur et opacité selon la valeur</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="192"/>
        <source>Transfer function on</source>
        <translation>Fonction de transfert activée</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="192"/>
        <source>Transfer function off</source>
        <translation>Fonction de transfert désactivée</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="196"/>
        <source>Custom</source>
        <translation>Personnalisé</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="210"/>
        <location filename="../ui/VolumePanel.cpp" line="221"/>
        <source>Greyscale opacity</source>
        <translation>Opacité en niveaux de gris</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="237"/>
        <source>Transfer function preset %1</source>
        <translation>Préréglage de fonction de transfert %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="264"/>
        <source>Colour</source>
        <translation>Couleur</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="270"/>
        <location filename="../ui/VolumePanel.cpp" line="291"/>
        <source>Hue</source>
        <translation>Teinte</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="274"/>
        <location filename="../ui/VolumePanel.cpp" line="292"/>
        <source>Saturation</source>
        <translation>Saturation</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="277"/>
        <location filename="../ui/VolumePanel.cpp" line="293"/>
        <source>Brightness</source>
        <translation>Luminosité</translation>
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
        <translation>Réinitialiser la couleur</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="312"/>
        <source>Region of interest</source>
        <translation>Région d&apos;intérêt</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="313"/>
        <source>Clip to the region</source>
        <translation>Découper selon la région</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="319"/>
        <source>ROI on</source>
        <translation>ROI activée</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="319"/>
        <source>ROI off</source>
        <translation>ROI désactivée</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="323"/>
        <source>Box</source>
        <translation>Boîte</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="323"/>
        <source>Sphere</source>
        <translation>Sphère</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="328"/>
        <source>ROI shape</source>
        <translation>Forme de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="330"/>
        <source>Clip meshes too</source>
        <translation>Découper aussi les maillages</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="336"/>
        <source>ROI mesh clipping</source>
        <translation>Découpe des maillages par la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="341"/>
        <source>Shape</source>
        <translation>Forme</translation>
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
        <translation>Centre (mm)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Size (mm)</source>
        <translation>Taille (mm)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="359"/>
        <source>Rotation (°)</source>
        <translation>Rotation (°)</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="399"/>
        <source>ROI centre</source>
        <translation>Centre de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="403"/>
        <source>ROI size</source>
        <translation>Taille de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="407"/>
        <source>ROI rotation</source>
        <translation>Rotation de la ROI</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="423"/>
        <source>Fit to segment</source>
        <translation>Ajuster au segment</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="439"/>
        <source>Segment %1</source>
        <translation>Segment %1</translation>
    </message>
    <message>
        <location filename="../ui/VolumePanel.cpp" line="463"/>
        <source>Fit ROI to segment</source>
        <translation>Ajuster la ROI au segment</translation>
    </message>
</context>
</TS>
