<?xml version="1.0" encoding="UTF-8"?>
<!--
  x3d2ogre: the normalised H-Anim document (what x3d2ogre's normalized option writes;
  docs/x3d2ogre.md "The normalised document") -> an OGRE 1.12 skeleton (ogre-xml.md §3).

  This stylesheet makes the skeleton's mapping decisions:
    - which humanoid: the first (the others are skipped with a warning [hanim.multiple]);
    - bone names: the joint's name; a known H-Anim 1.x or alias name becomes its 2.0 name
      (h:standard; a note [name.alias]) unless the parameter keep-names is 'true'; a joint without
      a name is unnamed_DEF, else unnamed_N (N = its h:index) [name.missing]; a repeated name gets
      _2, _3, ... [name.duplicate]; hanim-validate reads both markers back on the skeleton as the
      defects they stand for;
    - bone ids: the joint order (h:index), parents before children; the bone hierarchy is the
      joint tree;
    - which clips: every clip of the humanoid, in document order; names: the TimeSensor's DEF, or
      the HAnimMotion's name, else its DEF, else clipN (N = its position among the humanoid's
      clips, from 1); a repeated name gets _2, _3, ... [clip.duplicate]; a skinned humanoid's
      default pose (h:clip pose="default") is the animation default_pose unless a clip of the file
      has that name.
  The numbers are C++ (docs/x3d2ogre.md): each bone's bind pose comes from h:bind-pose, and an
  animation's tracks are written by the converter for
  every bone its clip moves, in place of <h:tracks clip="C"/>. What this stylesheet writes is read
  back and checked, then the OGRE skeleton is written by the converter (converters/x3d2ogre/
  skeleton_output.h): anything OGRE's skeleton does not have, or numbers other than the
  converter's, is an error naming the line here.

  Decisions are reported as <h:diagnostic severity rule ref [node] [suggestion]>message</h:diagnostic>
  anywhere in the output (ref: the h:ref of the element the message is about).

  Parameters: name (the output base name), keep-names ('true' keeps H-Anim 1.x names).
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform"
    xmlns:h="urn:hanim:x3d2ogre"
    xmlns:exsl="http://exslt.org/common"
    exclude-result-prefixes="exsl">
  <xsl:output method="xml" indent="yes" encoding="UTF-8"/>
  <xsl:param name="name" select="''"/>
  <xsl:param name="keep-names" select="'false'"/>

  <xsl:variable name="humanoid" select="(/X3D/Scene/HAnimHumanoid)[1]"/>
  <xsl:variable name="hi" select="$humanoid/@h:index"/>

  <!-- Each joint's bone name before duplicates are resolved. -->
  <xsl:variable name="base-names">
    <xsl:for-each select="$humanoid//HAnimJoint">
      <xsl:sort select="@h:index" data-type="number"/>
      <j index="{@h:index}" ref="{@h:ref}" def="{@DEF}" name="{@name}">
        <xsl:if test="parent::HAnimJoint"><xsl:attribute name="parent"><xsl:value-of select="../@h:index"/></xsl:attribute></xsl:if>
        <xsl:attribute name="base">
          <xsl:choose>
            <xsl:when test="string(@name) = '' and string(@DEF) != ''"><xsl:value-of select="concat('unnamed_', @DEF)"/></xsl:when>
            <xsl:when test="string(@name) = ''"><xsl:value-of select="concat('unnamed_', @h:index)"/></xsl:when>
            <xsl:when test="$keep-names != 'true' and @h:standard and @h:standard != @name">
              <xsl:value-of select="@h:standard"/>
            </xsl:when>
            <xsl:otherwise><xsl:value-of select="@name"/></xsl:otherwise>
          </xsl:choose>
        </xsl:attribute>
      </j>
    </xsl:for-each>
  </xsl:variable>
  <xsl:key name="by-base" match="j" use="@base"/>
  <xsl:key name="by-index" match="b" use="@index"/>

  <!-- The final names: the n-th joint of one base name is base_n (n >= 2). -->
  <xsl:variable name="bone-list">
    <xsl:for-each select="exsl:node-set($base-names)/j">
      <xsl:choose>
        <xsl:when test="count(key('by-base', @base)) = 1">
          <xsl:call-template name="bone-name"><xsl:with-param name="n" select="1"/></xsl:call-template>
        </xsl:when>
        <xsl:otherwise>
          <xsl:call-template name="bone-name">
            <xsl:with-param name="n" select="count(preceding-sibling::j[@base = current()/@base]) + 1"/>
          </xsl:call-template>
        </xsl:otherwise>
      </xsl:choose>
    </xsl:for-each>
  </xsl:variable>

  <!-- One <b index name [parent]/> for joint j (the context), and what its name says. -->
  <xsl:template name="bone-name">
    <xsl:param name="n"/>
    <b index="{@index}">
      <xsl:copy-of select="@parent"/>
      <xsl:attribute name="name">
        <xsl:value-of select="@base"/>
        <xsl:if test="$n != 1"><xsl:value-of select="concat('_', $n)"/></xsl:if>
      </xsl:attribute>
    </b>
    <xsl:choose>
      <xsl:when test="@name = ''">
        <h:diagnostic severity="warning" rule="name.missing" ref="{@ref}" node="{@def}">joint without a name; its bone is named '<xsl:value-of select="@base"/>'</h:diagnostic>
      </xsl:when>
      <xsl:when test="@base != @name">
        <h:diagnostic severity="note" rule="name.alias" ref="{@ref}" suggestion="{@base}">joint '<xsl:value-of select="@name"/>' is an H-Anim 1.x/alias name; its bone is named '<xsl:value-of select="@base"/>'</h:diagnostic>
      </xsl:when>
    </xsl:choose>
    <xsl:if test="$n != 1">
      <h:diagnostic severity="warning" rule="name.duplicate" ref="{@ref}" node="{@def}">a second joint is named '<xsl:value-of select="@base"/>'; its bone is named '<xsl:value-of select="concat(@base, '_', $n)"/>'</h:diagnostic>
    </xsl:if>
  </xsl:template>
  <xsl:variable name="bones" select="exsl:node-set($bone-list)/b"/>

  <xsl:template match="/">
    <skeleton blendmode="average" h:humanoid="{$hi}">
      <xsl:for-each select="/X3D/Scene/HAnimHumanoid[position() &gt; 1]">
        <h:diagnostic severity="warning" rule="hanim.multiple" ref="{@h:ref}">only the first humanoid of a file is converted; '<xsl:value-of select="@name"/>' is skipped</h:diagnostic>
      </xsl:for-each>
      <xsl:copy-of select="exsl:node-set($bone-list)/h:diagnostic"/>
      <bones>
        <xsl:for-each select="$bones">
          <xsl:variable name="b" select="h:bind-pose($hi, @index)"/>
          <bone id="{@index}" name="{@name}" h:joint="{@index}">
            <position x="{$b/@x}" y="{$b/@y}" z="{$b/@z}"/>
            <rotation angle="{$b/@angle}">
              <axis x="{$b/@ax}" y="{$b/@ay}" z="{$b/@az}"/>
            </rotation>
            <scale x="{$b/@sx}" y="{$b/@sy}" z="{$b/@sz}"/>
          </bone>
        </xsl:for-each>
      </bones>
      <!-- Always present: without it OgreXMLConverter 1.12 drops bone positions and animations. -->
      <bonehierarchy>
        <xsl:for-each select="$bones[@parent]">
          <boneparent bone="{@name}" parent="{key('by-index', @parent)/@name}"/>
        </xsl:for-each>
      </bonehierarchy>
      <xsl:call-template name="animations"/>
    </skeleton>
  </xsl:template>

  <!-- One animation per clip of the humanoid. -->
  <xsl:template name="animations">
    <xsl:variable name="clip-list">
      <xsl:for-each select="//h:clip[@humanoid = $hi]">
        <xsl:sort select="@index" data-type="number"/>
        <xsl:variable name="base">
          <xsl:choose>
            <xsl:when test="@pose = 'default'">default_pose</xsl:when>
            <xsl:when test="parent::HAnimMotion and string(../@name) != ''"><xsl:value-of select="../@name"/></xsl:when>
            <xsl:when test="string(../@DEF) != ''"><xsl:value-of select="../@DEF"/></xsl:when>
            <xsl:otherwise><xsl:value-of select="concat('clip', @index + 1)"/></xsl:otherwise>
          </xsl:choose>
        </xsl:variable>
        <c index="{@index}" length="{@length}" ref="{../@h:ref}" base="{$base}">
          <xsl:copy-of select="@pose"/>
        </c>
      </xsl:for-each>
    </xsl:variable>
    <!-- The default pose gives way to a clip of the file named default_pose. -->
    <xsl:variable name="clips"
                  select="exsl:node-set($clip-list)/c[not(@pose = 'default' and ../c[not(@pose)]/@base = 'default_pose')]"/>
    <xsl:if test="$clips">
      <animations>
        <xsl:for-each select="$clips">
          <xsl:variable name="n" select="count(preceding-sibling::c[@base = current()/@base]) + 1"/>
          <xsl:variable name="final">
            <xsl:choose>
              <xsl:when test="$n = 1"><xsl:value-of select="@base"/></xsl:when>
              <xsl:otherwise><xsl:value-of select="concat(@base, '_', $n)"/></xsl:otherwise>
            </xsl:choose>
          </xsl:variable>
          <xsl:if test="$n != 1">
            <h:diagnostic severity="warning" rule="clip.duplicate" ref="{@ref}">a second clip is named '<xsl:value-of select="@base"/>'; this one is named '<xsl:value-of select="$final"/>'</h:diagnostic>
          </xsl:if>
          <animation name="{$final}" length="{@length}">
            <tracks>
              <h:tracks clip="{@index}"/>
            </tracks>
          </animation>
        </xsl:for-each>
      </animations>
    </xsl:if>
  </xsl:template>
</xsl:stylesheet>
