<?xml version="1.0"?>
<skeleton>
  <bones>
    <bone id="0" name="humanoid_root">
      <position x="0" y="1" z="0"/>
      <rotation angle="0"><axis x="1" y="0" z="0"/></rotation>
    </bone>
    <bone id="1" name="l_hip">
      <position x="0.1" y="-0.05" z="0"/>
      <rotation angle="0.2"><axis x="0" y="0" z="1"/></rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="2" name="l_knee">
      <position x="0" y="-0.45" z="0"/>
      <rotation angle="0"><axis x="1" y="0" z="0"/></rotation>
    </bone>
  </bones>
  <bonehierarchy>
    <boneparent bone="l_hip" parent="humanoid_root"/>
    <boneparent bone="l_knee" parent="l_hip"/>
  </bonehierarchy>
  <animations>
    <animation name="swing" length="1">
      <tracks>
        <track bone="l_hip">
          <keyframes>
            <keyframe time="0"><translate x="0" y="0" z="0"/><rotate angle="0"><axis x="1" y="0" z="0"/></rotate></keyframe>
            <keyframe time="0.5"><translate x="0" y="0" z="0"/><rotate angle="0.5"><axis x="1" y="0" z="0"/></rotate><scale x="1" y="1" z="1"/></keyframe>
            <keyframe time="2"><translate x="0" y="0" z="0"/><rotate angle="0"><axis x="1" y="0" z="0"/></rotate></keyframe>
          </keyframes>
        </track>
      </tracks>
    </animation>
  </animations>
</skeleton>
