<skeleton blendmode="average">
  <bones>
    <bone id="0" name="humanoid_root">
      <position x="0" y="0.949999988" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="1" name="sacroiliac">
      <position x="0" y="0" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="2" name="l_hip">
      <position x="0.0900000036" y="-0.0500000007" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="3" name="l_knee">
      <position x="0" y="-0.419999987" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="4" name="l_talocrural">
      <position x="0" y="-0.419999987" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="5" name="r_hip">
      <position x="-0.0900000036" y="-0.0500000007" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="6" name="r_knee">
      <position x="0" y="-0.419999987" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
    <bone id="7" name="r_talocrural">
      <position x="0" y="-0.419999987" z="0"/>
      <rotation angle="0">
        <axis x="1" y="0" z="0"/>
      </rotation>
      <scale x="1" y="1" z="1"/>
    </bone>
  </bones>
  <bonehierarchy>
    <boneparent bone="sacroiliac" parent="humanoid_root"/>
    <boneparent bone="l_hip" parent="sacroiliac"/>
    <boneparent bone="l_knee" parent="l_hip"/>
    <boneparent bone="l_talocrural" parent="l_knee"/>
    <boneparent bone="r_hip" parent="sacroiliac"/>
    <boneparent bone="r_knee" parent="r_hip"/>
    <boneparent bone="r_talocrural" parent="r_knee"/>
  </bonehierarchy>
  <animations>
    <animation name="turn_left_half" length="1">
      <tracks>
        <track bone="sacroiliac">
          <keyframes>
            <keyframe time="0">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="0.5">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0.1745329098480163">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="1">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
          </keyframes>
        </track>
      </tracks>
    </animation>
    <animation name="turn_right_half" length="1">
      <tracks>
        <track bone="sacroiliac">
          <keyframes>
            <keyframe time="0">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="0.5">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0.1745329098480163">
                <axis x="-1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="1">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
          </keyframes>
        </track>
      </tracks>
    </animation>
  </animations>
</skeleton>
