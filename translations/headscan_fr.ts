<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>ColourBar</name>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>µm</source>
        <translation>µm</translation>
    </message>
</context>
<context>
    <name>DeviceCheckWizard</name>
    <message>
        <source>Device check</source>
        <translation>Vérification des appareils</translation>
    </message>
    <message>
        <source>Depth camera: %1</source>
        <translation>Caméra de profondeur : %1</translation>
    </message>
    <message>
        <source>Robot board: %1</source>
        <translation>Carte du robot : %1</translation>
    </message>
</context>
<context>
    <name>DeviceListPage</name>
    <message>
        <source>Depth camera (simulated)</source>
        <translation>Caméra de profondeur (simulée)</translation>
    </message>
    <message>
        <source>Composite sensor (simulated)</source>
        <translation>Capteur composite (simulé)</translation>
    </message>
    <message>
        <source>Robot (simulated)</source>
        <translation>Robot (simulé)</translation>
    </message>
    <message>
        <source>Depth camera (Kinect v2)</source>
        <translation>Caméra de profondeur (Kinect v2)</translation>
    </message>
    <message>
        <source>Arduino: composite sensor or robot</source>
        <translation>Arduino : capteur composite ou robot</translation>
    </message>
    <message>
        <source>Depth camera</source>
        <translation>Caméra de profondeur</translation>
    </message>
    <message>
        <source>Other USB device</source>
        <translation>Autre appareil USB</translation>
    </message>
    <message>
        <source>Attached devices</source>
        <translation>Appareils branchés</translation>
    </message>
    <message>
        <source>Devices headscan knows are checked for testing. The simulated devices are always available.</source>
        <translation>Les appareils connus de headscan sont cochés pour le test. Les appareils simulés sont toujours disponibles.</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Appareil</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>USB id</source>
        <translation>Identifiant USB</translation>
    </message>
    <message>
        <source>Scan again</source>
        <translation>Rechercher à nouveau</translation>
    </message>
    <message>
        <source>Simulated Kinect v2</source>
        <translation>Kinect v2 simulée</translation>
    </message>
    <message>
        <source>Simulated composite sensor (IMU, compass, encoders)</source>
        <translation>Capteur composite simulé (IMU, boussole, codeurs)</translation>
    </message>
    <message>
        <source>Simulated robot (13/16 rpm)</source>
        <translation>Robot simulé (13/16 tr/min)</translation>
    </message>
    <message>
        <source>USB device</source>
        <translation>Appareil USB</translation>
    </message>
    <message>
        <source>Robot board (serial port)</source>
        <translation>Carte du robot (port série)</translation>
    </message>
    <message>
        <source>Bus / address or port</source>
        <translation>Bus / adresse ou port</translation>
    </message>
    <message>
        <source>Robot board on serial port:</source>
        <translation>Carte du robot sur le port série :</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Ajouter</translation>
    </message>
    <message>
        <source>Scanning USB and serial ports</source>
        <translation>Recherche sur l&apos;USB et les ports série</translation>
    </message>
    <message>
        <source>Robot board (%1)</source>
        <translation>Carte du robot (%1)</translation>
    </message>
    <message numerus="yes">
        <source>%n serial port(s) that may be a robot board.</source>
        <translation>
            <numerusform>%n port série qui peut être une carte de robot.</numerusform>
            <numerusform>%n ports série qui peuvent être une carte de robot.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB device(s) found, %1 of them known to headscan. %2</source>
        <translation>
            <numerusform>%n appareil USB trouvé, %1 connu de headscan. %2</numerusform>
            <numerusform>%n appareils USB trouvés, dont %1 connus de headscan. %2</numerusform>
        </translation>
    </message>
    <message>
        <source>USB could not be enumerated: %1. %2 The simulated devices are always offered.</source>
        <translation>L&apos;USB n&apos;a pas pu être énuméré : %1. %2 Les appareils simulés sont toujours proposés.</translation>
    </message>
</context>
<context>
    <name>DeviceTestPage</name>
    <message>
        <source>Device tests</source>
        <translation>Tests des appareils</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Appareil</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Détails</translation>
    </message>
    <message>
        <source>Device test failed: %1</source>
        <translation>Échec du test de l&apos;appareil : %1</translation>
    </message>
    <message>
        <source>testing…</source>
        <translation>test…</translation>
    </message>
    <message>
        <source>Testing devices</source>
        <translation>Test des appareils</translation>
    </message>
    <message>
        <source>depth frame %1 × %2, %3% of pixels measured, %4 to %5 m</source>
        <translation>image de profondeur %1 × %2, %3 % des pixels mesurés, de %4 à %5 m</translation>
    </message>
    <message>
        <source>no depth frame arrived</source>
        <translation>aucune image de profondeur n&apos;est arrivée</translation>
    </message>
    <message>
        <source>the sensor sent no samples</source>
        <translation>le capteur n&apos;a envoyé aucun échantillon</translation>
    </message>
    <message>
        <source>the robot did not answer</source>
        <translation>le robot n&apos;a pas répondu</translation>
    </message>
    <message>
        <source>found on USB; this build has no live driver for it yet, so it cannot be streamed (use the simulated devices)</source>
        <translation>trouvé sur l&apos;USB ; cette version n&apos;a pas encore de pilote pour lui, il ne peut donc pas diffuser (utilisez les appareils simulés)</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>réussi</translation>
    </message>
    <message>
        <source>not tested</source>
        <translation>non testé</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>au repos</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en marche</translation>
    </message>
    <message>
        <source>emergency-stopped</source>
        <translation>en arrêt d&apos;urgence</translation>
    </message>
    <message>
        <source>stopped by its watchdog</source>
        <translation>arrêtée par son chien de garde</translation>
    </message>
    <message>
        <source>the board did not answer (details in the log)</source>
        <translation>la carte n&apos;a pas répondu (détails dans le journal)</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>échec</translation>
    </message>
    <message>
        <source>board %1, protocol %2, firmware %3, state %4; driven %5 s at 13 / 16 rpm: %6 IMU and %7 odometry samples, wheels %8 / %9 ticks; %10</source>
        <translation>carte %1, protocole %2, micrologiciel %3, état %4 ; roulé %5 s à 13 / 16 tr/min : %6 mesures IMU et %7 d&apos;odométrie, roues %8 / %9 impulsions ; %10</translation>
    </message>
    <message>
        <source>Each device is asked for data: a depth frame, sensor samples, encoder counts. A robot&apos;s wheels turn for half a second at 13 / 16 rpm, and its accelerometer must read gravity within %1 m/s².</source>
        <translation>Chaque appareil doit fournir des données : une image de profondeur, des mesures du capteur, les comptes des codeurs. Les roues d&apos;un robot tournent une demi-seconde à 13&#xa0;/&#xa0;16&#xa0;tr/⁠min, et son accéléromètre doit lire la pesanteur à %1 m/s² près.</translation>
    </message>
    <message>
        <source>%1 IMU samples in %2 s (%3 Hz), %4, field %5 µT</source>
        <translation>%1 mesures IMU en %2 s (%3 Hz), %4, champ %5 µT</translation>
    </message>
    <message>
        <source>encoders answer: %1 / %2 ticks in %3 s at %4 / %5 rpm (a circle of %6 m)</source>
        <translation>les codeurs répondent : %1 / %2 impulsions en %3 s à %4 / %5 tr/min (un cercle de %6 m)</translation>
    </message>
    <message>
        <source>|⁠g|⁠&#xa0;=&#xa0;%1&#xa0;m/s², expected %2&#xa0;±&#xa0;%3&#xa0;m/s²</source>
        <translation>|⁠g|⁠&#xa0;=&#xa0;%1&#xa0;m/s², attendu %2&#xa0;±&#xa0;%3&#xa0;m/s²</translation>
    </message>
</context>
<context>
    <name>Document</name>
    <message>
        <source>Mesh</source>
        <translation>Maillage</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>Nuage de points</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>Sélection</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>Comparaison</translation>
    </message>
</context>
<context>
    <name>FileFormats</name>
    <message>
        <source>All supported (*.ply *.obj *.stl *.off *.pcd)</source>
        <translation>Tous les formats pris en charge (*.ply *.obj *.stl *.off *.pcd)</translation>
    </message>
    <message>
        <source>PLY meshes and clouds (*.ply)</source>
        <translation>Maillages et nuages PLY (*.ply)</translation>
    </message>
    <message>
        <source>Wavefront OBJ (*.obj)</source>
        <translation>Wavefront OBJ (*.obj)</translation>
    </message>
    <message>
        <source>STL (*.stl)</source>
        <translation>STL (*.stl)</translation>
    </message>
    <message>
        <source>OFF (*.off)</source>
        <translation>OFF (*.off)</translation>
    </message>
    <message>
        <source>PCL point clouds (*.pcd)</source>
        <translation>Nuages de points PCL (*.pcd)</translation>
    </message>
    <message>
        <source>PLY, binary (*.ply)</source>
        <translation>PLY, binaire (*.ply)</translation>
    </message>
    <message>
        <source>STL, binary (*.stl)</source>
        <translation>STL, binaire (*.stl)</translation>
    </message>
</context>
<context>
    <name>HausdorffAlignPage</name>
    <message>
        <source>Alignment</source>
        <translation>Alignement</translation>
    </message>
    <message>
        <source>Scans from different devices sit in different frames: bring the mesh onto the reference before measuring.</source>
        <translation>Les numérisations de différents appareils sont dans des repères différents : amenez le maillage sur la référence avant de mesurer.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <source>None: the meshes are already aligned</source>
        <translation>Aucun : les maillages sont déjà alignés</translation>
    </message>
    <message>
        <source>Automatic: principal axes, then ICP</source>
        <translation>Automatique : axes principaux, puis ICP</translation>
    </message>
    <message>
        <source>Point pairs picked on both meshes, then ICP</source>
        <translation>Paires de points choisies sur les deux maillages, puis ICP</translation>
    </message>
    <message>
        <source>Solve a uniform scale too</source>
        <translation>Estimer aussi une échelle uniforme</translation>
    </message>
    <message>
        <source>For a reference in other units or a print of another size</source>
        <translation>Pour une référence dans d&apos;autres unités ou une impression d&apos;une autre taille</translation>
    </message>
    <message>
        <source>Refine point pairs with ICP</source>
        <translation>Affiner les paires de points par ICP</translation>
    </message>
    <message>
        <source>Align</source>
        <translation>Aligner</translation>
    </message>
    <message>
        <source>Point pairs: click a point on A (left), then the same point on B (right)</source>
        <translation>Paires de points : cliquez un point sur A (à gauche), puis le même point sur B (à droite)</translation>
    </message>
    <message>
        <source>on A</source>
        <translation>sur A</translation>
    </message>
    <message>
        <source>on B</source>
        <translation>sur B</translation>
    </message>
    <message>
        <source>Clear pairs</source>
        <translation>Effacer les paires</translation>
    </message>
    <message>
        <source>Alignment failed: %1</source>
        <translation>Échec de l&apos;alignement : %1</translation>
    </message>
    <message>
        <source>Alignment cancelled.</source>
        <translation>Alignement annulé.</translation>
    </message>
    <message>
        <source>Press Align to start.</source>
        <translation>Appuyez sur Aligner pour commencer.</translation>
    </message>
    <message>
        <source>Aligning…</source>
        <translation>Alignement…</translation>
    </message>
    <message>
        <source>Aligning</source>
        <translation>Alignement</translation>
    </message>
    <message>
        <source>Aligned %1 onto %2: %3</source>
        <translation>%1 aligné sur %2 : %3</translation>
    </message>
    <message numerus="yes">
        <source>ICP: %n iteration</source>
        <translation>
            <numerusform>ICP : %n itération</numerusform>
            <numerusform>ICP : %n itérations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>ICP: %n iterations</source>
        <translation>
            <numerusform>ICP : %n itération</numerusform>
            <numerusform>ICP : %n itérations</numerusform>
        </translation>
    </message>
    <message>
        <source>Rotation: %1°</source>
        <translation>Rotation : %1°</translation>
    </message>
    <message>
        <source>Translation: %1 mm</source>
        <translation>Translation : %1 mm</translation>
    </message>
    <message>
        <source>Scale: %1</source>
        <translation>Échelle : %1</translation>
    </message>
    <message>
        <source>%1, converged</source>
        <translation>%1, convergé</translation>
    </message>
    <message>
        <source>%1, not converged</source>
        <translation>%1, non convergé</translation>
    </message>
    <message>
        <source>Pairs kept: %1 %</source>
        <translation>Paires conservées : %1 %</translation>
    </message>
    <message>
        <source>RMS point-to-plane: %1</source>
        <translation>RMS point-plan : %1</translation>
    </message>
</context>
<context>
    <name>HausdorffPickPage</name>
    <message>
        <source>Meshes to compare</source>
        <translation>Maillages à comparer</translation>
    </message>
    <message>
        <source>The distance is measured from the samples of the mesh (A) to the surface of the reference (B), and back.</source>
        <translation>La distance est mesurée des échantillons du maillage (A) à la surface de la référence (B), et inversement.</translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation>Maillages</translation>
    </message>
    <message>
        <source>Open reference file…</source>
        <translation>Ouvrir un fichier de référence…</translation>
    </message>
    <message>
        <source>Mesh (A, sampled):</source>
        <translation>Maillage (A, échantillonné) :</translation>
    </message>
    <message>
        <source>Reference (B):</source>
        <translation>Référence (B) :</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>mètres</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>millimètres</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>centimètres</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>pouces</translation>
    </message>
    <message>
        <source>Coordinates are in:</source>
        <translation>Coordonnées en :</translation>
    </message>
    <message>
        <source>Sampling (as MeshLab&apos;s Hausdorff filter)</source>
        <translation>Échantillonnage (comme le filtre Hausdorff de MeshLab)</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>Sommets</translation>
    </message>
    <message>
        <source>Faces (Monte Carlo)</source>
        <translation>Faces (Monte-Carlo)</translation>
    </message>
    <message>
        <source>Metro (vertices, edges and faces)</source>
        <translation>Metro (sommets, arêtes et faces)</translation>
    </message>
    <message>
        <source>Edges</source>
        <translation>Arêtes</translation>
    </message>
    <message>
        <source>as many as A has vertices</source>
        <translation>autant que de sommets de A</translation>
    </message>
    <message>
        <source>Both directions (A → B and B → A)</source>
        <translation>Dans les deux sens (A → B et B → A)</translation>
    </message>
    <message>
        <source>Samples on:</source>
        <translation>Échantillons sur :</translation>
    </message>
    <message>
        <source>Number of samples:</source>
        <translation>Nombre d&apos;échantillons :</translation>
    </message>
    <message>
        <source>Open reference</source>
        <translation>Ouvrir la référence</translation>
    </message>
    <message>
        <source>Choose two different meshes.</source>
        <translation>Choisissez deux maillages différents.</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <source>%1: a point cloud cannot be a reference; choose a mesh</source>
        <translation>%1 : un nuage de points ne peut pas servir de référence ; choisissez un maillage</translation>
    </message>
    <message>
        <source>file units</source>
        <translation>unités du fichier</translation>
    </message>
</context>
<context>
    <name>HausdorffResultPage</name>
    <message>
        <source>Distances</source>
        <translation>Distances</translation>
    </message>
    <message>
        <source>Blue is close, red is far. Finish adds the coloured mesh and its figures to the document.</source>
        <translation>Bleu : proche, rouge : loin. Terminer ajoute le maillage coloré et ses valeurs au document.</translation>
    </message>
    <message>
        <source>Compute again</source>
        <translation>Recalculer</translation>
    </message>
    <message>
        <source>Export report…</source>
        <translation>Exporter le rapport…</translation>
    </message>
    <message>
        <source>Export comparison report</source>
        <translation>Exporter le rapport de comparaison</translation>
    </message>
    <message>
        <source>JSON report (*.json);;CSV table (*.csv)</source>
        <translation>Rapport JSON (*.json);;Tableau CSV (*.csv)</translation>
    </message>
    <message>
        <source>The comparison failed: %1</source>
        <translation>La comparaison a échoué : %1</translation>
    </message>
    <message>
        <source>Cancelled. Press Compute again to restart.</source>
        <translation>Annulé. Appuyez sur Recalculer pour relancer.</translation>
    </message>
    <message>
        <source>Measuring distances…</source>
        <translation>Mesure des distances…</translation>
    </message>
    <message>
        <source>Comparing</source>
        <translation>Comparaison</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Sens</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2)</source>
        <translation>%1 : écriture impossible (%2)</translation>
    </message>
    <message>
        <source>Comparison report written to %1</source>
        <translation>Rapport de comparaison écrit dans %1</translation>
    </message>
    <message>
        <source>Min (%1)</source>
        <translation>Min (%1)</translation>
    </message>
    <message>
        <source>Max (%1)</source>
        <translation>Max (%1)</translation>
    </message>
    <message>
        <source>Mean (%1)</source>
        <translation>Moyenne (%1)</translation>
    </message>
    <message>
        <source>RMS (%1)</source>
        <translation>RMS (%1)</translation>
    </message>
    <message>
        <source>Hausdorff distance</source>
        <translation>Distance de Hausdorff</translation>
    </message>
    <message>
        <source>Hausdorff, % of A&apos;s diagonal</source>
        <translation>Hausdorff, % de la diagonale de A</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 samples on A, %2 on B; %3 ignored. Colour range %4 to %5.</source>
        <translation>%1 échantillons sur A, %2 sur B ; %3 ignorés. Plage de couleurs de %4 à %5.</translation>
    </message>
    <message numerus="yes">
        <source>%n sample beyond the colour range (the last bar).</source>
        <translation>
            <numerusform>%n échantillon au-delà de la plage de couleurs (la dernière barre).</numerusform>
            <numerusform>%n échantillons au-delà de la plage de couleurs (la dernière barre).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples beyond the colour range (the last bar).</source>
        <translation>
            <numerusform>%n échantillon au-delà de la plage de couleurs (la dernière barre).</numerusform>
            <numerusform>%n échantillons au-delà de la plage de couleurs (la dernière barre).</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt; %1 %</source>
        <translation>&lt; %1 %</translation>
    </message>
    <message>
        <source>Hausdorff, every point (to 0.01 mm)</source>
        <translation>Hausdorff, en tout point (à 0,01 mm)</translation>
    </message>
    <message>
        <source>The largest distance over every point of the surfaces, searched to 0.01 mm. The samples&apos; maximum above can only fall short of it.</source>
        <translation>La plus grande distance sur tous les points des surfaces, cherchée à 0,01 mm près. Le maximum des échantillons ci-dessus ne peut que lui être inférieur.</translation>
    </message>
</context>
<context>
    <name>HausdorffWizard</name>
    <message>
        <source>Hausdorff comparison</source>
        <translation>Comparaison de Hausdorff</translation>
    </message>
    <message>
        <source>%1 vs %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Comparison %1: Hausdorff %2 mm</source>
        <translation>Comparaison %1 : Hausdorff %2 mm</translation>
    </message>
</context>
<context>
    <name>HeadCropEditPage</name>
    <message>
        <source>Adjust the selection</source>
        <translation>Ajuster la sélection</translation>
    </message>
    <message>
        <source>The kept part is in colour, the rest is faded. Move the plane or the prism; the crop follows.</source>
        <translation>La partie conservée est en couleur, le reste est estompé. Déplacez le plan ou le prisme ; la découpe suit.</translation>
    </message>
    <message>
        <source>Plane</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Height along the normal:</source>
        <translation>Hauteur selon la normale :</translation>
    </message>
    <message>
        <source>Tilt about x:</source>
        <translation>Inclinaison autour de x :</translation>
    </message>
    <message>
        <source>Tilt about y:</source>
        <translation>Inclinaison autour de y :</translation>
    </message>
    <message>
        <source>Prism</source>
        <translation>Prisme</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Top:</source>
        <translation>Haut :</translation>
    </message>
    <message>
        <source>Polygon size:</source>
        <translation>Taille du polygone :</translation>
    </message>
    <message>
        <source>Polygon shift x:</source>
        <translation>Décalage du polygone en x :</translation>
    </message>
    <message>
        <source>Polygon shift y:</source>
        <translation>Décalage du polygone en y :</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Réinitialiser</translation>
    </message>
    <message>
        <source>Result in the plane frame (z up, plane at z = 0)</source>
        <translation>Résultat dans le repère du plan (z vers le haut, plan à z = 0)</translation>
    </message>
    <message>
        <source>Nothing to keep: %1</source>
        <translation>Rien à conserver : %1</translation>
    </message>
    <message>
        <source>Reset the selection</source>
        <translation>Réinitialiser la sélection</translation>
    </message>
    <message>
        <source>Cropping</source>
        <translation>Découpe</translation>
    </message>
    <message>
        <source>Height above the plane (below it when negative)</source>
        <translation>Hauteur au-dessus du plan (au-dessous si négative)</translation>
    </message>
    <message>
        <source>Bottom:</source>
        <translation>Bas :</translation>
    </message>
    <message numerus="yes">
        <source>%n piece</source>
        <translation>
            <numerusform>%n morceau</numerusform>
            <numerusform>%n morceaux</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n pieces</source>
        <translation>
            <numerusform>%n morceau</numerusform>
            <numerusform>%n morceaux</numerusform>
        </translation>
    </message>
    <message>
        <source>Kept %1 of %2 triangles (%3 in the prism, %4); area %5 cm².</source>
        <translation>%1 triangles conservés sur %2 (%3 dans le prisme, %4) ; aire %5 cm².</translation>
    </message>
</context>
<context>
    <name>HeadCropSourcePage</name>
    <message>
        <source>Reconstruction and algorithm</source>
        <translation>Reconstruction et algorithme</translation>
    </message>
    <message>
        <source>The selection finds the support plane (a table) or the crown (a seated person) and keeps the prism above or below it.</source>
        <translation>La sélection trouve le plan support (une table) ou le sommet du crâne (une personne assise) et garde le prisme au-dessus ou au-dessous.</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Entrée</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Mesh to crop:</source>
        <translation>Maillage à découper :</translation>
    </message>
    <message>
        <source>Camera poses:</source>
        <translation>Poses de la caméra :</translation>
    </message>
    <message>
        <source>Algorithm</source>
        <translation>Algorithme</translation>
    </message>
    <message>
        <source>Head model on a table (Algorithm 1: support plane and prism)</source>
        <translation>Modèle de tête sur une table (algorithme 1 : plan support et prisme)</translation>
    </message>
    <message>
        <source>Seated person (Algorithm 2: crown plane and bust depth)</source>
        <translation>Personne assise (algorithme 2 : plan du sommet et profondeur du buste)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>The automatic selection failed: %1</source>
        <translation>La sélection automatique a échoué : %1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Annulé.</translation>
    </message>
    <message>
        <source>Assumed: a 1 m circle round the mesh</source>
        <translation>Supposées : un cercle de 1 m autour du maillage</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>Session %1</translation>
    </message>
    <message>
        <source>Finding the selection…</source>
        <translation>Recherche de la sélection…</translation>
    </message>
    <message>
        <source>Automatic selection</source>
        <translation>Sélection automatique</translation>
    </message>
    <message>
        <source>Selection found (%1 support points).</source>
        <translation>Sélection trouvée (%1 points support).</translation>
    </message>
    <message>
        <source>Assumed camera height above the mesh&apos;s top:</source>
        <translation>Hauteur supposée de la caméra au-dessus du haut du maillage :</translation>
    </message>
    <message>
        <source>Bust depth below the crown:</source>
        <translation>Profondeur du buste sous le sommet du crâne :</translation>
    </message>
    <message>
        <source>How far down from the crown the seated person&apos;s bust is kept</source>
        <translation>Jusqu&apos;où, sous le sommet du crâne, le buste de la personne assise est conservé</translation>
    </message>
</context>
<context>
    <name>HeadCropWizard</name>
    <message>
        <source>Head crop</source>
        <translation>Découpe de la tête</translation>
    </message>
    <message>
        <source>%1 (head)</source>
        <translation>%1 (tête)</translation>
    </message>
    <message>
        <source>Selection recorded in %1</source>
        <translation>Sélection enregistrée dans %1</translation>
    </message>
    <message>
        <source>Head cropped: %1 triangles kept</source>
        <translation>Tête découpée : %1 triangles conservés</translation>
    </message>
</context>
<context>
    <name>HistogramWidget</name>
    <message>
        <source>Distance histogram (A → B), samples per bin</source>
        <translation>Histogramme des distances (A → B), échantillons par classe</translation>
    </message>
    <message>
        <source>No data yet</source>
        <translation>Pas encore de données</translation>
    </message>
    <message numerus="yes">
        <source>%n sample beyond %1 (the last bar)</source>
        <translation>
            <numerusform>%n échantillon au-delà de %1 (la dernière barre)</numerusform>
            <numerusform>%n échantillons au-delà de %1 (la dernière barre)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples beyond %1 (the last bar)</source>
        <translation>
            <numerusform>%n échantillon au-delà de %1 (la dernière barre)</numerusform>
            <numerusform>%n échantillons au-delà de %1 (la dernière barre)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Languages</name>
    <message>
        <source>French</source>
        <translation>français</translation>
    </message>
    <message>
        <source>Simplified Chinese</source>
        <translation>chinois simplifié</translation>
    </message>
    <message>
        <source>English</source>
        <translation>anglais</translation>
    </message>
</context>
<context>
    <name>LayerPanel</name>
    <message>
        <source>Layer</source>
        <translation>Calque</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Renommer</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>Couleur…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
</context>
<context>
    <name>LiveScanRunPage</name>
    <message>
        <source>Scanning</source>
        <translation>Numérisation</translation>
    </message>
    <message>
        <source>Left: the depth image. Right: the model as fused so far, seen from the camera.</source>
        <translation>À gauche : l&apos;image de profondeur. À droite : le modèle fusionné jusqu&apos;ici, vu de la caméra.</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Profondeur</translation>
    </message>
    <message>
        <source>Model (raycast)</source>
        <translation>Modèle (lancer de rayons)</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Stop and build the mesh</source>
        <translation>Arrêter et construire le maillage</translation>
    </message>
    <message>
        <source>The scan failed: %1</source>
        <translation>La numérisation a échoué : %1</translation>
    </message>
    <message>
        <source>Scan cancelled; nothing kept.</source>
        <translation>Numérisation annulée ; rien n&apos;est conservé.</translation>
    </message>
    <message>
        <source>Press Start.</source>
        <translation>Appuyez sur Démarrer.</translation>
    </message>
    <message>
        <source>Preparing the simulator…</source>
        <translation>Préparation du simulateur…</translation>
    </message>
    <message>
        <source>Tracking: good</source>
        <translation>Suivi : bon</translation>
    </message>
    <message>
        <source>Tracking: LOST</source>
        <translation>Suivi : PERDU</translation>
    </message>
    <message>
        <source>Tracking: recovered</source>
        <translation>Suivi : rétabli</translation>
    </message>
    <message>
        <source>Frame rejected</source>
        <translation>Image rejetée</translation>
    </message>
    <message>
        <source>Loop covered: %p%</source>
        <translation>Tour couvert : %p %</translation>
    </message>
    <message>
        <source>Building the mesh…</source>
        <translation>Construction du maillage…</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n frame(s) fused, mesh of %1 triangles. Finish adds it to the document.</source>
        <translation>
            <numerusform>Terminé : %n image fusionnée, maillage de %1 triangles. Terminer l&apos;ajoute au document.</numerusform>
            <numerusform>Terminé : %n images fusionnées, maillage de %1 triangles. Terminer l&apos;ajoute au document.</numerusform>
        </translation>
    </message>
    <message>
        <source>Frame %1 of %2 · %3 frames/s</source>
        <translation>Image %1 sur %2 · %3 images/s</translation>
    </message>
    <message>
        <source>Simulator truth (not used by the scan): camera position error so far %1 mm RMS.</source>
        <translation>Vérité du simulateur (non utilisée par le scan) : erreur de position de la caméra jusqu&apos;ici %1 mm RMS.</translation>
    </message>
    <message>
        <source>Scan again</source>
        <translation>Numériser à nouveau</translation>
    </message>
</context>
<context>
    <name>LiveScanSetupPage</name>
    <message>
        <source>Camera and reconstruction</source>
        <translation>Caméra et reconstruction</translation>
    </message>
    <message>
        <source>The robot carries the camera once round the subject; the frames are fused as they arrive.</source>
        <translation>Le robot fait faire un tour complet à la caméra autour du sujet ; les images sont fusionnées à leur arrivée.</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Simulated Kinect v2: head model on a table</source>
        <translation>Kinect v2 simulée : modèle de tête sur une table</translation>
    </message>
    <message>
        <source>Simulated Kinect v2: seated person</source>
        <translation>Kinect v2 simulée : personne assise</translation>
    </message>
    <message>
        <source>Depth camera:</source>
        <translation>Caméra de profondeur :</translation>
    </message>
    <message>
        <source>Frames over the loop:</source>
        <translation>Images sur la boucle :</translation>
    </message>
    <message>
        <source>Live Kinect v2 cameras appear here once the Device check finds one.</source>
        <translation>Les Kinect v2 réelles apparaissent ici dès que la vérification des appareils en trouve une.</translation>
    </message>
    <message>
        <source>Reconstruction (KinectFusion)</source>
        <translation>Reconstruction (KinectFusion)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Volume (voxels per side):</source>
        <translation>Volume (voxels par côté) :</translation>
    </message>
    <message>
        <source>Voxel size:</source>
        <translation>Taille des voxels :</translation>
    </message>
    <message>
        <source>Weight of the ICP pose (the rest: IMU and odometry):</source>
        <translation>Poids de la pose ICP (le reste : IMU et odométrie) :</translation>
    </message>
</context>
<context>
    <name>LiveScanWizard</name>
    <message>
        <source>Live scan</source>
        <translation>Numérisation en direct</translation>
    </message>
    <message>
        <source>Scan (%1 frames)</source>
        <translation>Numérisation (%1 images)</translation>
    </message>
    <message>
        <source>Scan added: %1 triangles</source>
        <translation>Numérisation ajoutée : %1 triangles</translation>
    </message>
</context>
<context>
    <name>Log</name>
    <message>
        <source>info</source>
        <translation>info</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>avertissement</translation>
    </message>
    <message>
        <source>error</source>
        <translation>erreur</translation>
    </message>
    <message>
        <source>%1 %2: %3</source>
        <extracomment>A log line: time, level, message (&quot;14:02:11 info: Saved bust&quot;).</extracomment>
        <translation>%1 %2 : %3</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Started: %1</source>
        <translation>Démarré : %1</translation>
    </message>
    <message>
        <source>Done: %1</source>
        <translation>Terminé : %1</translation>
    </message>
    <message>
        <source>Cancelled: %1 (the document is unchanged)</source>
        <translation>Annulé : %1 (le document est inchangé)</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 a échoué : %2</translation>
    </message>
    <message>
        <source>headscan studio ready. Open a mesh (Ctrl+O), drop files here, or build the procedural bust (Ctrl+B).</source>
        <translation>headscan studio est prêt. Ouvrez un maillage (Ctrl+O), déposez des fichiers ici ou construisez le buste procédural (Ctrl+B).</translation>
    </message>
    <message>
        <source>Rename layer</source>
        <translation>Renommer le calque</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nom :</translation>
    </message>
    <message>
        <source>headscan studio</source>
        <translation>headscan studio</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>Open a mesh or point cloud (PLY, OBJ, STL, OFF, PCD)</source>
        <translation>Ouvrir un maillage ou un nuage de points (PLY, OBJ, STL, OFF, PCD)</translation>
    </message>
    <message>
        <source>Open &amp;Session…</source>
        <translation>Ouvrir une &amp;session…</translation>
    </message>
    <message>
        <source>Open a scanning session or a TUM RGB-D sequence</source>
        <translation>Ouvrir une session de numérisation ou une séquence TUM RGB-D</translation>
    </message>
    <message>
        <source>&amp;Save Layer As…</source>
        <translation>&amp;Enregistrer le calque sous…</translation>
    </message>
    <message>
        <source>Save the current layer (PLY, STL, OBJ, OFF)</source>
        <translation>Enregistrer le calque courant (PLY, STL, OBJ, OFF)</translation>
    </message>
    <message>
        <source>Save Screens&amp;hot…</source>
        <translation>Enregistrer une capture d&apos;écra&amp;n…</translation>
    </message>
    <message>
        <source>Save the 3D view as a PNG image</source>
        <translation>Enregistrer la vue 3D en image PNG</translation>
    </message>
    <message>
        <source>New Procedural &amp;Bust</source>
        <translation>Nouveau &amp;buste procédural</translation>
    </message>
    <message>
        <source>Build the built-in head-and-shoulders subject</source>
        <translation>Construire le sujet intégré (tête et épaules)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>Effacer la liste</translation>
    </message>
    <message>
        <source>&amp;Rename Layer…</source>
        <translation>&amp;Renommer le calque…</translation>
    </message>
    <message>
        <source>Layer &amp;Colour…</source>
        <translation>&amp;Couleur du calque…</translation>
    </message>
    <message>
        <source>Show/&amp;Hide Layer</source>
        <translation>Afficher/&amp;masquer le calque</translation>
    </message>
    <message>
        <source>&amp;Delete Layer</source>
        <translation>&amp;Supprimer le calque</translation>
    </message>
    <message>
        <source>&amp;Reset View</source>
        <translation>&amp;Réinitialiser la vue</translation>
    </message>
    <message>
        <source>Fit everything in the view (Home)</source>
        <translation>Tout cadrer dans la vue (Début)</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>&amp;Face</translation>
    </message>
    <message>
        <source>Look at the face (Ctrl+1)</source>
        <translation>Regarder le visage (Ctrl+1)</translation>
    </message>
    <message>
        <source>&amp;Left</source>
        <translation>&amp;Gauche</translation>
    </message>
    <message>
        <source>Look from the subject&apos;s left (Ctrl+2)</source>
        <translation>Regarder depuis la gauche du sujet (Ctrl+2)</translation>
    </message>
    <message>
        <source>R&amp;ight</source>
        <translation>&amp;Droite</translation>
    </message>
    <message>
        <source>Look from the subject&apos;s right (Ctrl+3)</source>
        <translation>Regarder depuis la droite du sujet (Ctrl+3)</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Dos</translation>
    </message>
    <message>
        <source>Look at the back of the head (Ctrl+4)</source>
        <translation>Regarder l&apos;arrière de la tête (Ctrl+4)</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>De&amp;ssus</translation>
    </message>
    <message>
        <source>Look down on the crown (Ctrl+5)</source>
        <translation>Regarder le sommet du crâne (Ctrl+5)</translation>
    </message>
    <message>
        <source>&amp;Measure Distance</source>
        <translation>&amp;Mesurer une distance</translation>
    </message>
    <message>
        <source>Click two points to measure the distance between them (M)</source>
        <translation>Cliquez deux points pour mesurer leur distance (M)</translation>
    </message>
    <message>
        <source>&amp;Cancel Running Task</source>
        <translation>&amp;Annuler la tâche en cours</translation>
    </message>
    <message>
        <source>Stop the running task; the document stays as it was (Esc)</source>
        <translation>Arrêter la tâche en cours ; le document reste tel quel (Échap)</translation>
    </message>
    <message>
        <source>&amp;Device Check…</source>
        <translation>Vérification des &amp;appareils…</translation>
    </message>
    <message>
        <source>List and test the attached devices</source>
        <translation>Lister et tester les appareils branchés</translation>
    </message>
    <message>
        <source>&amp;Robot Loop…</source>
        <translation>Boucle du &amp;robot…</translation>
    </message>
    <message>
        <source>Drive the robot round the subject</source>
        <translation>Faire tourner le robot autour du sujet</translation>
    </message>
    <message>
        <source>&amp;Live Scan…</source>
        <translation>Numérisation en &amp;direct…</translation>
    </message>
    <message>
        <source>Scan the subject (on the simulator or a live camera)</source>
        <translation>Numériser le sujet (simulateur ou caméra réelle)</translation>
    </message>
    <message>
        <source>&amp;Head Crop…</source>
        <translation>Découpe de la &amp;tête…</translation>
    </message>
    <message>
        <source>Cut the head or bust out of a reconstruction</source>
        <translation>Découper la tête ou le buste dans une reconstruction</translation>
    </message>
    <message>
        <source>&amp;Scale to Printer…</source>
        <translation>Mise à l&apos;échelle pour l&apos;&amp;imprimante…</translation>
    </message>
    <message>
        <source>Scale, close and export the model for a printer</source>
        <translation>Mettre à l&apos;échelle, fermer et exporter le modèle pour une imprimante</translation>
    </message>
    <message>
        <source>Hausdorff &amp;Comparison…</source>
        <translation>&amp;Comparaison de Hausdorff…</translation>
    </message>
    <message>
        <source>Compare a mesh with a reference scan</source>
        <translation>Comparer un maillage à une numérisation de référence</translation>
    </message>
    <message>
        <source>&amp;Printer Hosts…</source>
        <translation>&amp;Hôtes d&apos;impression…</translation>
    </message>
    <message>
        <source>&amp;About headscan studio</source>
        <translation>À &amp;propos de headscan studio</translation>
    </message>
    <message>
        <source>Undo (Ctrl+Z)</source>
        <translation>Annuler (Ctrl+Z)</translation>
    </message>
    <message>
        <source>Redo (Ctrl+Shift+Z)</source>
        <translation>Rétablir (Ctrl+Maj+Z)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Outils</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Barre d&apos;outils principale</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Calques</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Propriétés</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <source>&lt;empty&gt;</source>
        <translation>&lt;vide&gt;</translation>
    </message>
    <message>
        <source>Left drag: orbit · middle drag: pan · wheel: zoom · M: measure</source>
        <translation>Glisser gauche : orbite · glisser milieu : déplacer · molette : zoom · M : mesurer</translation>
    </message>
    <message>
        <source>No translation found for %1.</source>
        <translation>Aucune traduction trouvée pour %1.</translation>
    </message>
    <message>
        <source>Language: %1</source>
        <translation>Langue : %1</translation>
    </message>
    <message>
        <source>Opening session %1</source>
        <translation>Ouverture de la session %1</translation>
    </message>
    <message>
        <source>Session %1 opened</source>
        <translation>Session %1 ouverte</translation>
    </message>
    <message>
        <source>%1: not a format headscan reads (PLY, OBJ, STL, OFF, PCD)</source>
        <translation>%1 : format non lu par headscan (PLY, OBJ, STL, OFF, PCD)</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <source>file units</source>
        <translation>unités du fichier</translation>
    </message>
    <message>
        <source>Saved %1 to %2</source>
        <translation>%1 enregistré dans %2</translation>
    </message>
    <message>
        <source>Building the procedural bust</source>
        <translation>Construction du buste procédural</translation>
    </message>
    <message>
        <source>Procedural bust</source>
        <translation>Buste procédural</translation>
    </message>
    <message>
        <source>%1: the screenshot could not be written</source>
        <translation>%1 : la capture d&apos;écran n&apos;a pas pu être écrite</translation>
    </message>
    <message>
        <source>Screenshot saved to %1</source>
        <translation>Capture d&apos;écran enregistrée dans %1</translation>
    </message>
    <message>
        <source>Open meshes or point clouds</source>
        <translation>Ouvrir des maillages ou des nuages de points</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Ouvrir le dossier de session</translation>
    </message>
    <message>
        <source>Save layer</source>
        <translation>Enregistrer le calque</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Enregistrer la capture d&apos;écran</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <source>Layer colour</source>
        <translation>Couleur du calque</translation>
    </message>
    <message>
        <source>Printer hosts</source>
        <translation>Hôtes d&apos;impression</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>API key</source>
        <translation>Clé API</translation>
    </message>
    <message>
        <source>stored</source>
        <translation>enregistrée</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <source>leave empty to keep the stored key</source>
        <translation>laisser vide pour garder la clé enregistrée</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>Adresse :</translation>
    </message>
    <message>
        <source>API key:</source>
        <translation>Clé API :</translation>
    </message>
    <message>
        <source>Add or update</source>
        <translation>Ajouter ou mettre à jour</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <source>About headscan studio</source>
        <translation>À propos de headscan studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;headscan studio %1&lt;/h3&gt;&lt;p&gt;Scan a head with a depth camera carried round it by a robot, fuse, crop, scale to a printer and compare with a reference scan.&lt;/p&gt;&lt;p&gt;After Zhang, Han, Dong and El Saddik, &lt;i&gt;Development of an Automatic 3D Human Head Scanning-Printing System&lt;/i&gt;.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;headscan studio %1&lt;/h3&gt;&lt;p&gt;Numériser une tête avec une caméra de profondeur portée autour d&apos;elle par un robot, fusionner, découper, mettre à l&apos;échelle d&apos;une imprimante et comparer à une numérisation de référence.&lt;/p&gt;&lt;p&gt;D&apos;après Zhang, Han, Dong et El Saddik, &lt;i&gt;Development of an Automatic 3D Human Head Scanning-Printing System&lt;/i&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Annuler : %1</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rétablir : %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>There is no wizard named %1.</source>
        <translation>Il n’y a pas d’assistant nommé %1.</translation>
    </message>
    <message>
        <source>%1 failed (details in the log)</source>
        <translation>%1 a échoué (détails dans le journal)</translation>
    </message>
</context>
<context>
    <name>PathPlot</name>
    <message>
        <source>grid %1 m</source>
        <translation>grille de %1 m</translation>
    </message>
</context>
<context>
    <name>PropertiesPanel</name>
    <message>
        <source>not closed</source>
        <translation>non fermé</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>No layer selected.</source>
        <translation>Aucun calque sélectionné.</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>Couleur…</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Aire</translation>
    </message>
    <message>
        <source>%1 cm²</source>
        <translation>%1 cm²</translation>
    </message>
    <message>
        <source>Volume</source>
        <translation>Volume</translation>
    </message>
    <message>
        <source>%1 cm³</source>
        <translation>%1 cm³</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Composantes</translation>
    </message>
    <message>
        <source>Watertight</source>
        <translation>Étanche</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <source>Boundary edges</source>
        <translation>Arêtes de bord</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Unités</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>mètres</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>Sommets</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>Triangles</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <source>Size (x × y × z)</source>
        <translation>Taille (x × y × z)</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Référence</translation>
    </message>
    <message>
        <source>Hausdorff distance</source>
        <translation>Distance de Hausdorff</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>calcul…</translation>
    </message>
    <message>
        <source>Mean (A → B)</source>
        <translation>Moyenne (A → B)</translation>
    </message>
    <message>
        <source>RMS (A → B)</source>
        <translation>RMS (A → B)</translation>
    </message>
    <message>
        <source>%1 × %2 × %3 mm</source>
        <translation>%1 × %2 × %3 mm</translation>
    </message>
    <message>
        <source>Hausdorff, every point</source>
        <translation>Hausdorff, en tout point</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Add layer &quot;%1&quot;</source>
        <translation>Ajouter le calque « %1 »</translation>
    </message>
    <message>
        <source>Delete layer &quot;%1&quot;</source>
        <translation>Supprimer le calque « %1 »</translation>
    </message>
    <message>
        <source>Show &quot;%1&quot;</source>
        <translation>Afficher « %1 »</translation>
    </message>
    <message>
        <source>Hide &quot;%1&quot;</source>
        <translation>Masquer « %1 »</translation>
    </message>
    <message>
        <source>Colour of &quot;%1&quot;</source>
        <translation>Couleur de « %1 »</translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>Renommer « %1 » en « %2 »</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>&lt; &amp;Back</source>
        <translation>&lt; &amp;Précédent</translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation>&amp;Suivant &gt;</translation>
    </message>
    <message>
        <source>Commit</source>
        <translation>Valider</translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation>&amp;Terminer</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
</context>
<context>
    <name>RobotLoopRunPage</name>
    <message>
        <source>Driving the loop</source>
        <translation>Parcours de la boucle</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>ARRÊT D&apos;URGENCE</translation>
    </message>
    <message>
        <source>The robot could not start: %1</source>
        <translation>Le robot n&apos;a pas pu démarrer : %1</translation>
    </message>
    <message>
        <source>Loop open</source>
        <translation>Boucle ouverte</translation>
    </message>
    <message>
        <source>Starting the robot</source>
        <translation>Démarrage du robot</translation>
    </message>
    <message>
        <source>Robot emergency stop at %1 s</source>
        <translation>Arrêt d&apos;urgence du robot à %1 s</translation>
    </message>
    <message>
        <source>true path (simulator)</source>
        <translation>trajectoire réelle (simulateur)</translation>
    </message>
    <message>
        <source>odometry</source>
        <translation>odométrie</translation>
    </message>
    <message>
        <source>Loop open: %1° of 360° turned</source>
        <translation>Boucle ouverte : %1° sur 360° parcourus</translation>
    </message>
    <message>
        <source>Blue: odometry from the encoders. Orange: the hardware pose (IMU attitude and odometry distance) the reconstruction uses. Grey band: the simulator&apos;s true path.</source>
        <translation>Bleu : l&apos;odométrie des codeurs. Orange : la pose matérielle (attitude de l&apos;IMU et distance de l&apos;odométrie) qu&apos;utilise la reconstruction. Bande grise : le vrai trajet du simulateur.</translation>
    </message>
    <message>
        <source>Press Start. One loop takes %1 s.</source>
        <translation>Appuyez sur Démarrer. Un tour prend %1 s.</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <source>Drive the loop again</source>
        <translation>Refaire le tour</translation>
    </message>
    <message>
        <source>Starting the robot…</source>
        <translation>Démarrage du robot…</translation>
    </message>
    <message>
        <source>Loop closed after %1 s, %2 cm from the start by odometry</source>
        <translation>Boucle fermée après %1 s, à %2 cm du départ selon l&apos;odométrie</translation>
    </message>
    <message>
        <source>IMU + odometry (hardware pose)</source>
        <translation>IMU + odométrie (pose matérielle)</translation>
    </message>
    <message>
        <source>Loop closed: %1° turned in %2 s; the robot stopped %3 cm from its start.</source>
        <translation>Boucle fermée : %1° parcourus en %2 s ; le robot s&apos;est arrêté à %3 cm de son départ.</translation>
    </message>
    <message>
        <source>Planned loop: %1 s; driven: %2 s (the wheels slip a little on the floor).</source>
        <translation>Tour prévu : %1 s ; parcouru : %2 s (les roues glissent un peu sur le sol).</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>Arrêté.</translation>
    </message>
    <message>
        <source>t = %1 s of the %2 s loop</source>
        <translation>t = %1 s sur un tour de %2 s</translation>
    </message>
    <message>
        <source>Simulator truth (a real robot does not know it): odometry %1 cm off, IMU + odometry %2 cm off.</source>
        <translation>Vérité du simulateur (inconnue d&apos;un vrai robot) : odométrie décalée de %1 cm, IMU + odométrie de %2 cm.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: motors off. This run cannot be finished: Cancel closes the wizard and resets the robot.</source>
        <translation>ARRÊT D&apos;URGENCE : moteurs coupés. Ce parcours ne peut pas être terminé : Annuler ferme l&apos;assistant et réarme le robot.</translation>
    </message>
</context>
<context>
    <name>RobotLoopSetupPage</name>
    <message>
        <source>Robot and loop</source>
        <translation>Robot et boucle</translation>
    </message>
    <message>
        <source>The wheels turn at constant, different speeds, so the robot drives a circle round the subject.</source>
        <translation>Les roues tournent à des vitesses constantes et différentes : le robot décrit un cercle autour du sujet.</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Boucle</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> rpm</source>
        <translation> tr/min</translation>
    </message>
    <message>
        <source>Circle radius:</source>
        <translation>Rayon du cercle :</translation>
    </message>
    <message>
        <source>Left (inner) wheel:</source>
        <translation>Roue gauche (intérieure) :</translation>
    </message>
    <message>
        <source>Right (outer) wheel:</source>
        <translation>Roue droite (extérieure) :</translation>
    </message>
    <message>
        <source>Sensor height:</source>
        <translation>Hauteur du capteur :</translation>
    </message>
    <message>
        <source>The outer (right) wheel must turn faster than the inner one, or the robot does not circle.</source>
        <translation>La roue extérieure (droite) doit tourner plus vite que l&apos;intérieure, sinon le robot ne tourne pas en rond.</translation>
    </message>
    <message>
        <source>Axle track for this radius: %1 mm. One loop takes %2 s (%3 m driven); the encoders give %4 ticks per wheel turn, %5 mm of floor per tick.</source>
        <translation>Voie de l&apos;essieu pour ce rayon : %1 mm. Une boucle dure %2 s (%3 m parcourus) ; les codeurs donnent %4 impulsions par tour de roue, %5 mm de sol par impulsion.</translation>
    </message>
</context>
<context>
    <name>RobotLoopWizard</name>
    <message>
        <source>Robot loop</source>
        <translation>Boucle du robot</translation>
    </message>
</context>
<context>
    <name>ScaleExportPage</name>
    <message>
        <source>Printable file</source>
        <translation>Fichier imprimable</translation>
    </message>
    <message>
        <source>The shell is closed and given a flat base, then written as an STL in millimetres.</source>
        <translation>La coque est fermée et dotée d&apos;une base plane, puis écrite en STL en millimètres.</translation>
    </message>
    <message>
        <source>STL file</source>
        <translation>Fichier STL</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Make printable and write STL</source>
        <translation>Rendre imprimable et écrire le STL</translation>
    </message>
    <message>
        <source>Slice and send</source>
        <translation>Trancher et envoyer</translation>
    </message>
    <message>
        <source>Slice (PrusaSlicer)</source>
        <translation>Trancher (PrusaSlicer)</translation>
    </message>
    <message>
        <source>Send to printer host</source>
        <translation>Envoyer à l&apos;hôte d&apos;impression</translation>
    </message>
    <message>
        <source>Print time:</source>
        <translation>Durée d&apos;impression :</translation>
    </message>
    <message>
        <source>Host:</source>
        <translation>Hôte :</translation>
    </message>
    <message>
        <source>Write STL</source>
        <translation>Écrire le STL</translation>
    </message>
    <message>
        <source>STL files (*.stl)</source>
        <translation>Fichiers STL (*.stl)</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 a échoué : %2</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Annulé.</translation>
    </message>
    <message>
        <source>PrusaSlicer is not installed</source>
        <translation>PrusaSlicer n&apos;est pas installé</translation>
    </message>
    <message>
        <source>slice to estimate</source>
        <translation>trancher pour estimer</translation>
    </message>
    <message>
        <source>Building the printable shell…</source>
        <translation>Construction de la coque imprimable…</translation>
    </message>
    <message>
        <source>Making the print</source>
        <translation>Préparation de l&apos;impression</translation>
    </message>
    <message>
        <source>Slicing</source>
        <translation>Tranchage</translation>
    </message>
    <message>
        <source>%1 (%2 layers, %3 g of filament)</source>
        <translation>%1 (%2 couches, %3 g de filament)</translation>
    </message>
    <message>
        <source>Sending to %1</source>
        <translation>Envoi vers %1</translation>
    </message>
    <message>
        <source>Sent: %1</source>
        <translation>Envoyé : %1</translation>
    </message>
    <message>
        <source>No printer host - add one in Settings</source>
        <translation>Aucun hôte d&apos;impression - ajoutez-en un dans les Paramètres</translation>
    </message>
    <message>
        <source>It fits the %1.</source>
        <translation>Elle tient dans l&apos;imprimante %1.</translation>
    </message>
    <message>
        <source>It does NOT fit the %1.</source>
        <translation>Elle ne tient PAS dans l&apos;imprimante %1.</translation>
    </message>
    <message>
        <source>Written to %1</source>
        <translation>Écrite dans %1</translation>
    </message>
    <message>
        <source>%1 written: %2</source>
        <translation>%1 écrit : %2</translation>
    </message>
    <message>
        <source>Printed size (scaled model): %1
%2
The printable shell is measured when it is written.</source>
        <translation>Taille imprimée (modèle mis à l&apos;échelle) : %1
%2
La coque imprimable est mesurée une fois écrite.</translation>
    </message>
    <message>
        <source>Printed size (printable shell): %1 × %2 × %3 mm, %4&#xa0;triangles.</source>
        <translation>Taille imprimée (coque imprimable) : %1 × %2 × %3 mm, %4&#xa0;triangles.</translation>
    </message>
</context>
<context>
    <name>ScaleSetupPage</name>
    <message>
        <source>Printer and scale</source>
        <translation>Imprimante et échelle</translation>
    </message>
    <message>
        <source>Choose the printer and how large the bust is printed. The box is the printer&apos;s build volume.</source>
        <translation>Choisissez l&apos;imprimante et la taille d&apos;impression du buste. La boîte est le volume d&apos;impression.</translation>
    </message>
    <message>
        <source>Model and printer</source>
        <translation>Modèle et imprimante</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>mètres</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>millimètres</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>centimètres</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modèle :</translation>
    </message>
    <message>
        <source>Model units:</source>
        <translation>Unités du modèle :</translation>
    </message>
    <message>
        <source>Printer:</source>
        <translation>Imprimante :</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Échelle</translation>
    </message>
    <message>
        <source>Fit the build volume</source>
        <translation>Remplir le volume d&apos;impression</translation>
    </message>
    <message>
        <source>A given height</source>
        <translation>Une hauteur donnée</translation>
    </message>
    <message>
        <source>Life size</source>
        <translation>Grandeur nature</translation>
    </message>
    <message>
        <source>The paper&apos;s rule (build volume / camera loop)</source>
        <translation>La règle de l&apos;article (volume d&apos;impression / boucle de la caméra)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Rule:</source>
        <translation>Règle :</translation>
    </message>
    <message>
        <source>Printed height:</source>
        <translation>Hauteur imprimée :</translation>
    </message>
    <message>
        <source>Margin in the volume:</source>
        <translation>Marge dans le volume :</translation>
    </message>
    <message>
        <source>Camera loop extent:</source>
        <translation>Étendue de la boucle de la caméra :</translation>
    </message>
    <message>
        <source>The largest extent of the camera loop in x or y: the paper&apos;s rule scales by the printer&apos;s volume over it.</source>
        <translation>La plus grande étendue de la boucle de la caméra en x ou en y : la règle de l&apos;article met à l&apos;échelle par le volume de l&apos;imprimante divisé par celle-ci.</translation>
    </message>
    <message>
        <source>Printable shell</source>
        <translation>Coque imprimable</translation>
    </message>
    <message>
        <source>solid</source>
        <translation>plein</translation>
    </message>
    <message>
        <source>Hollow, wall thickness:</source>
        <translation>Creux, épaisseur de paroi :</translation>
    </message>
    <message>
        <source>Grid resolution:</source>
        <translation>Résolution de la grille :</translation>
    </message>
    <message>
        <source>%1 (%2 × %3 × %4 mm)</source>
        <translation>%1 (%2 × %3 × %4 mm)</translation>
    </message>
    <message>
        <source>Choose a model and a printer.</source>
        <translation>Choisissez un modèle et une imprimante.</translation>
    </message>
    <message>
        <source>Too large for this printer: %1</source>
        <translation>Trop grand pour cette imprimante : %1</translation>
    </message>
    <message>
        <source>Printed size (scaled model): %1</source>
        <translation>Taille imprimée (modèle mis à l&apos;échelle) : %1</translation>
    </message>
    <message>
        <source>The printable shell of the next page is %1 mm lower (its base is cut flat) and within a voxel (%2 mm) of this size otherwise.</source>
        <translation>La coque imprimable de la page suivante est %1 mm moins haute (sa base est coupée à plat) et, pour le reste, à un voxel (%2 mm) près de cette taille.</translation>
    </message>
</context>
<context>
    <name>ScaleWizard</name>
    <message>
        <source>Scale to printer</source>
        <translation>Mise à l&apos;échelle pour l&apos;imprimante</translation>
    </message>
    <message>
        <source>%1 (print, %2)</source>
        <translation>%1 (impression, %2)</translation>
    </message>
    <message>
        <source>%1, turned 90°</source>
        <translation>%1, tourné de 90°</translation>
    </message>
    <message>
        <source>%1 × %2 × %3 mm</source>
        <translation>%1 × %2 × %3 mm</translation>
    </message>
    <message>
        <source>Scale: %1</source>
        <translation>Échelle : %1</translation>
    </message>
</context>
<context>
    <name>TaskStatus</name>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Cancel the running task (Esc)</source>
        <translation>Annuler la tâche en cours (Échap)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Annulation…</translation>
    </message>
</context>
<context>
    <name>UsbDevices</name>
    <message>
        <source>no USB bus is visible here (no /dev/bus/usb, e.g. inside a container without a USB pass-through)</source>
        <translation>aucun bus USB n&apos;est visible ici (pas de /dev/bus/usb, par exemple dans un conteneur sans accès USB)</translation>
    </message>
    <message>
        <source>no permission to read /dev/bus/usb (add a udev rule or join the plugdev group)</source>
        <translation>pas le droit de lire /dev/bus/usb (ajoutez une règle udev ou rejoignez le groupe plugdev)</translation>
    </message>
    <message>
        <source>libusb failed with %1</source>
        <translation>libusb a échoué : %1</translation>
    </message>
    <message>
        <source>the enumeration failed unexpectedly</source>
        <translation>l&apos;énumération a échoué de façon inattendue</translation>
    </message>
</context>
<context>
    <name>View3D</name>
    <message>
        <source>Click two points on a surface</source>
        <translation>Cliquez deux points sur une surface</translation>
    </message>
    <message>
        <source>Click the second point</source>
        <translation>Cliquez le second point</translation>
    </message>
    <message>
        <source>Distance: %1 mm</source>
        <translation>Distance : %1 mm</translation>
    </message>
    <message>
        <source>Distance: %1 %2</source>
        <translation>Distance : %1 %2</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>headscan studio: scan, crop, print, compare.</source>
        <translation>headscan studio : numériser, découper, imprimer, comparer.</translation>
    </message>
    <message>
        <source>User interface language (en, fr, zh_CN).</source>
        <translation>Langue de l&apos;interface (en, fr, zh_CN).</translation>
    </message>
    <message>
        <source>Start with the procedural bust.</source>
        <translation>Démarrer avec le buste procédural.</translation>
    </message>
    <message>
        <source>Meshes, point clouds or session folders to open.</source>
        <translation>Maillages, nuages de points ou dossiers de session à ouvrir.</translation>
    </message>
    <message>
        <source>Print start-up timestamps (ms since main) on stderr.</source>
        <translation>Affiche les temps du démarrage (ms depuis main) sur stderr.</translation>
    </message>
    <message>
        <source>Quit once the opened layers are drawn (benchmarks).</source>
        <translation>Quitte dès que les calques ouverts sont affichés (mesures de performance).</translation>
    </message>
</context>
</TS>
