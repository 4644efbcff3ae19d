<?xml version="1.0" encoding="UTF-8"?>
<!--
  x3d2ogre: the converter's triangle model (hanim-mesh, docs/x3d2ogre.md "The intermediate
  document") -> OGRE 1.12 .mesh.xml (ogre-xml.md §2).

  The structural mapping is here: one submesh per material with its own vertex buffer (no shared
  geometry), triangle lists, the vertex attribute flags, whether bone assignments are written,
  the skeleton link. Triangulation, vertex splitting, normals and weight selection (at most 4 per
  vertex, summing to 1) were done in C++ before. The long lists (the <vertex>, <face> and
  <vertexboneassignment> elements of submesh @index) are written by C++ in place of the
  placeholders h:vertices, h:faces and h:bone-assignments (converters/x3d2ogre/xslt_bulk.h): mapping them
  node by node made libxslt allocate per vertex attribute (issue 3, speed).
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform"
    xmlns:h="urn:hanim:x3d2ogre"
    exclude-result-prefixes="h">
  <xsl:output method="xml" indent="yes" encoding="UTF-8"/>
  <xsl:param name="name" select="''"/>

  <xsl:template match="/hanim-mesh">
    <mesh>
      <submeshes>
        <xsl:apply-templates select="submesh"/>
      </submeshes>
      <xsl:if test="@skeleton">
        <skeletonlink name="{@skeleton}"/>
      </xsl:if>
    </mesh>
  </xsl:template>

  <xsl:template match="submesh">
    <submesh material="{@material}" usesharedvertices="false" use32bitindexes="{@wide-indices}" operationtype="triangle_list">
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
  </xsl:template>
</xsl:stylesheet>
