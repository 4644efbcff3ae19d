<?xml version="1.0"?>
<!-- pha-spec R11.4: each setting carries its value in a `value` attribute; options on the command
     line win over these. rootDir is relative to this file's folder, file relative to rootDir. -->
<phaConfig>
  <rootDir value="."/>
  <model value="Mira.mesh"/>
  <material value="Mira/SkinMaterial"/>
  <transition value="2"/>
  <file value="Walks.pha"/>
</phaConfig>
