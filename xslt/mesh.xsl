<?xml version="1.0" encoding="UTF-8"?>
<!--
  x3d2ogre: the normalised H-Anim document (docs/x3d2ogre.md "The normalised document") -> an OGRE
  1.12 mesh (ogre-xml.md §2).

  The converter groups the humanoid's shapes into one submesh per distinct material and lists them
  as <h:submesh> elements in the HAnimHumanoid, each with the Appearance of its first Shape; it did
  the triangulation, vertex splitting, normals and weights (at most 4 per vertex, summing to 1).
  This stylesheet makes the mesh's mapping decisions:
    - material names: BASE/<Material DEF>, else BASE/<Appearance DEF>, else BASE/materialN (N = the
      submesh's position, from 1); characters other than letters, digits, '_', '-' and '.' in a DEF
      become '_'; a repeated name gets _2, _3, ...; the .material file the converter writes uses
      these names;
    - the submesh order: the converter's;
    - the OGRE structure: one vertex buffer per submesh (no shared geometry), triangle lists, the
      vertex attribute flags, bone assignments, the skeleton link.
  The lists are C++: the converter writes the <face>, <vertex> and <vertexboneassignment> elements
  of submesh S in place of <h:faces submesh="S"/>, <h:vertices submesh="S"/> and
  <h:bone-assignments submesh="S"/>. What this stylesheet writes is read back and checked, then
  the mesh is written by the converter (converters/x3d2ogre/mesh_output.h).

  Parameters: name (the output base name), humanoid (the h:index of the humanoid the skeleton
  stylesheet chose), skeleton (the skeleton file the mesh links to).
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform"
    xmlns:h="urn:hanim:x3d2ogre"
    xmlns:exsl="http://exslt.org/common"
    exclude-result-prefixes="exsl">
  <xsl:output method="xml" indent="yes" encoding="UTF-8"/>
  <xsl:param name="name" select="''"/>
  <xsl:param name="humanoid" select="'0'"/>
  <xsl:param name="skeleton" select="''"/>

  <xsl:variable name="safe" select="'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.'"/>
  <xsl:variable name="underscores" select="'________________________________________________________________'"/>
  <!-- What an OGRE .material script cannot hold in a name: white space, quotes, braces. -->
  <xsl:variable name="script-unsafe"> &#9;&#10;&#13;"'{}</xsl:variable>

  <!-- Each submesh's material name before duplicates are resolved. -->
  <xsl:variable name="name-list">
    <xsl:for-each select="/X3D/Scene/HAnimHumanoid[@h:index = $humanoid]/h:submesh">
      <xsl:variable name="def">
        <xsl:choose>
          <xsl:when test="string(Appearance/Material/@DEF) != ''"><xsl:value-of select="Appearance/Material/@DEF"/></xsl:when>
          <xsl:otherwise><xsl:value-of select="Appearance/@DEF"/></xsl:otherwise>
        </xsl:choose>
      </xsl:variable>
      <xsl:variable name="hint">
        <xsl:call-template name="safe-name">
          <xsl:with-param name="text" select="string($def)"/>
        </xsl:call-template>
      </xsl:variable>
      <m index="{@index}" hint="{$hint}">
        <xsl:attribute name="base">
          <xsl:choose>
            <xsl:when test="$hint != ''"><xsl:value-of select="$hint"/></xsl:when>
            <xsl:otherwise><xsl:value-of select="concat('material', @index + 1)"/></xsl:otherwise>
          </xsl:choose>
        </xsl:attribute>
      </m>
    </xsl:for-each>
  </xsl:variable>
  <xsl:key name="by-base" match="m" use="@base"/>

  <!-- Characters outside $safe become '_'. -->
  <xsl:template name="safe-name">
    <xsl:param name="text"/>
    <xsl:variable name="bad" select="translate($text, $safe, '')"/>
    <xsl:choose>
      <xsl:when test="$bad = ''"><xsl:value-of select="$text"/></xsl:when>
      <xsl:when test="string-length($bad) &lt;= string-length($underscores)">
        <xsl:value-of select="translate($text, $bad, $underscores)"/>
      </xsl:when>
      <xsl:otherwise>
        <xsl:call-template name="safe-name">
          <xsl:with-param name="text" select="translate($text, substring($bad, 1, string-length($underscores)), $underscores)"/>
        </xsl:call-template>
      </xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template match="/">
    <mesh>
      <submeshes>
        <xsl:for-each select="/X3D/Scene/HAnimHumanoid[@h:index = $humanoid]/h:submesh">
          <xsl:variable name="index" select="@index"/>
          <xsl:variable name="material">
            <xsl:for-each select="exsl:node-set($name-list)/m[@index = $index]">
              <xsl:variable name="n" select="count(preceding-sibling::m[@base = current()/@base]) + 1"/>
              <xsl:choose>
                <xsl:when test="$n = 1"><xsl:value-of select="concat($name, '/', @base)"/></xsl:when>
                <xsl:when test="@hint != ''"><xsl:value-of select="concat($name, '/', @hint, '_', $n)"/></xsl:when>
                <xsl:otherwise><xsl:value-of select="concat($name, '/material_', $n)"/></xsl:otherwise>
              </xsl:choose>
            </xsl:for-each>
          </xsl:variable>
          <submesh material="{translate($material, string($script-unsafe), '________')}" usesharedvertices="false"
                   use32bitindexes="{@wide-indices}" operationtype="triangle_list" h:submesh="{@index}">
            <faces count="{@triangles}">
              <h:faces submesh="{@index}"/>
            </faces>
            <geometry vertexcount="{@vertices}">
              <vertexbuffer positions="true" normals="{@normals}" colours_diffuse="{@colours}" texture_coords="{@uvsets}">
                <xsl:if test="@uvsets = '1'">
                  <xsl:attribute name="texture_coord_dimensions_0">float2</xsl:attribute>
                </xsl:if>
                <h:vertices submesh="{@index}"/>
              </vertexbuffer>
            </geometry>
            <xsl:if test="@assignments &gt; 0">
              <boneassignments>
                <h:bone-assignments submesh="{@index}"/>
              </boneassignments>
            </xsl:if>
          </submesh>
        </xsl:for-each>
      </submeshes>
      <skeletonlink name="{$skeleton}"/>
    </mesh>
  </xsl:template>
</xsl:stylesheet>
