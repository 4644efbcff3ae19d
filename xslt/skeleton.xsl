<?xml version="1.0" encoding="UTF-8"?>
<!--
  x3d2ogre: the converter's model of a humanoid skeleton (hanim-model, docs/x3d2ogre.md
  "The intermediate document") -> OGRE 1.12 .skeleton.xml (ogre-xml.md §3).

  The structural mapping is here: bones with ids in model order, the bone hierarchy from the
  parent names, one animation per clip, one track per animated bone. The maths is C++ (namespace
  urn:hanim:x3d2ogre, prefix h): rotations become unit axis + angle (h:axis-angle); a track's
  keyframe list (one <keyframe> per key, a delta from the bind pose, ogre-xml.md §5.2) is written
  by C++ in place of the placeholder <h:keyframes clip="C" track="T"/> (converters/x3d2ogre/xslt_bulk.h),
  because mapping it node by node made libxslt allocate per keyframe attribute (issue 3, speed). h:delta-translate,
  h:delta-rotate and h:delta-scale remain available for edited copies. Parameter `name`: the
  output base name (unused by default; for users' copies).
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform"
    xmlns:h="urn:hanim:x3d2ogre"
    xmlns:str="http://exslt.org/strings"
    exclude-result-prefixes="h str">
  <xsl:output method="xml" indent="yes" encoding="UTF-8"/>
  <xsl:param name="name" select="''"/>

  <xsl:template match="/hanim-model">
    <skeleton blendmode="average">
      <bones>
        <xsl:apply-templates select="skeleton/bone"/>
      </bones>
      <!-- Always present: without it OgreXMLConverter 1.12 drops bone positions and animations. -->
      <bonehierarchy>
        <xsl:for-each select="skeleton/bone[@parent]">
          <boneparent bone="{@name}" parent="{@parent}"/>
        </xsl:for-each>
      </bonehierarchy>
      <xsl:if test="clips/clip">
        <animations>
          <xsl:apply-templates select="clips/clip"/>
        </animations>
      </xsl:if>
    </skeleton>
  </xsl:template>

  <xsl:template match="bone">
    <xsl:variable name="p" select="str:tokenize(@position, ' ')"/>
    <xsl:variable name="r" select="str:tokenize(h:axis-angle(@orientation), ' ')"/>
    <xsl:variable name="s" select="str:tokenize(@scale, ' ')"/>
    <bone id="{@id}" name="{@name}">
      <position x="{$p[1]}" y="{$p[2]}" z="{$p[3]}"/>
      <rotation angle="{$r[1]}">
        <axis x="{$r[2]}" y="{$r[3]}" z="{$r[4]}"/>
      </rotation>
      <scale x="{$s[1]}" y="{$s[2]}" z="{$s[3]}"/>
    </bone>
  </xsl:template>

  <xsl:template match="clip">
    <animation name="{@name}" length="{@length}">
      <tracks>
        <xsl:apply-templates select="track"/>
      </tracks>
    </animation>
  </xsl:template>

  <xsl:template match="track">
    <track bone="{@bone}">
      <keyframes>
        <h:keyframes clip="{../@index}" track="{@index}"/>
      </keyframes>
    </track>
  </xsl:template>
</xsl:stylesheet>
