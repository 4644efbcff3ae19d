<?xml version="1.0"?>
<mesh>
  <submeshes>
    <submesh material="Skin" usesharedvertices="false" use32bitindexes="false" operationtype="triangle_list">
      <faces count="1">
        <face v1="0" v2="1" v3="2"/>
      </faces>
      <geometry vertexcount="3">
        <vertexbuffer positions="true" normals="true" texture_coords="1" texture_coord_dimensions_0="2">
          <vertex><position x="0" y="0" z="0"/><normal x="0" y="0" z="1"/><texcoord u="0" v="0"/></vertex>
          <vertex><position x="1" y="0" z="0"/><normal x="0" y="0" z="1"/><texcoord u="1" v="0"/></vertex>
          <vertex><position x="0" y="1" z="0"/><normal x="0" y="0" z="1"/><texcoord u="0" v="1"/></vertex>
        </vertexbuffer>
      </geometry>
      <boneassignments>
        <vertexboneassignment vertexindex="0" boneindex="0" weight="1"/>
        <vertexboneassignment vertexindex="1" boneindex="1" weight="0.5"/>
        <vertexboneassignment vertexindex="1" boneindex="0" weight="0.5"/>
      </boneassignments>
    </submesh>
  </submeshes>
  <skeletonlink name="legs.skeleton"/>
</mesh>
