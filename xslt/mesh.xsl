<?xml version="1.0" encoding="UTF-8"?>
<!--
  x3d2ogre: the converter's triangle model (hanim-mesh, docs/x3d2ogre.md "The intermediate
  document") -> OGRE 1.12 .mesh.xml (ogre-xml.md §2).

  The structural mapping is here: one submesh per material with its own vertex buffer (no shared
  geometry), triangle lists, the vertex attributes present, bone assignments, the skeleton link.
  Triangulation, vertex splitting, normals and weight selection (at most 4 per vertex, summing
  to 1) were done in C++ before.
-->
<xsl:stylesheet version="1.0" xmlns:xsl="http://www.w3.org/1999/XSL/Transform">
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
      <faces count="{count(t)}">
        <xsl:for-each select="t">
          <face v1="{@a}" v2="{@b}" v3="{@c}"/>
        </xsl:for-each>
      </faces>
      <geometry vertexcount="{@vertices}">
        <vertexbuffer positions="true" normals="{@normals}" colours_diffuse="{@colours}" texture_coords="{@uvsets}">
          <xsl:if test="@uvsets = '1'">
            <xsl:attribute name="texture_coord_dimensions_0">float2</xsl:attribute>
          </xsl:if>
          <xsl:for-each select="v">
            <vertex>
              <position x="{@x}" y="{@y}" z="{@z}"/>
              <xsl:if test="@nx">
                <normal x="{@nx}" y="{@ny}" z="{@nz}"/>
              </xsl:if>
              <xsl:if test="@c">
                <colour_diffuse value="{@c}"/>
              </xsl:if>
              <xsl:if test="@u">
                <texcoord u="{@u}" v="{@v}"/>
              </xsl:if>
            </vertex>
          </xsl:for-each>
        </vertexbuffer>
      </geometry>
      <xsl:if test="w">
        <boneassignments>
          <xsl:for-each select="w">
            <vertexboneassignment vertexindex="{@v}" boneindex="{@bone}" weight="{@weight}"/>
          </xsl:for-each>
        </boneassignments>
      </xsl:if>
    </submesh>
  </xsl:template>
</xsl:stylesheet>
