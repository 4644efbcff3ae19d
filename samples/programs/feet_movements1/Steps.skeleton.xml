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
    <animation name="left_step" length="0.899999976">
      <tracks>
        <track bone="l_hip">
          <keyframes>
            <keyframe time="0">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="0.449999988">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0.43633232394966365">
                <axis x="-1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="0.899999976">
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
    <animation name="right_step" length="0.899999976">
      <tracks>
        <track bone="r_hip">
          <keyframes>
            <keyframe time="0">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0">
                <axis x="1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="0.449999988">
              <translate x="0" y="0" z="0"/>
              <rotate angle="0.43633232394966365">
                <axis x="-1" y="0" z="0"/>
              </rotate>
              <scale x="1" y="1" z="1"/>
            </keyframe>
            <keyframe time="0.899999976">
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
