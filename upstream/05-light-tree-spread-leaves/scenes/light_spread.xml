<cycles>
  <integrator max_bounce="4" sample_clamp_direct="0" sample_clamp_indirect="0" use_light_tree="true" />
  <transform matrix="1 -0 0 0 0 0.429934 0.902861 0 0 0.902861 -0.429934 0 0 -5.5 3.2 1">
    <camera width="960" height="540" camera_type="perspective" fov="0.698132" />
  </transform>
  <shader name="floor">
    <diffuse_bsdf name="bsdf" color="0.6 0.6 0.6" />
    <connect from="bsdf bsdf" to="output surface" />
  </shader>
  <shader name="wall">
    <diffuse_bsdf name="bsdf" color="0.7 0.6 0.5" />
    <connect from="bsdf bsdf" to="output surface" />
  </shader>
  <state shader="floor">
    <mesh P="-6 -4 0 6 -4 0 6 6 0 -6 6 0" nverts="4" verts="0 1 2 3" />
  </state>
  <state shader="wall">
    <mesh P="-6 3 0 6 3 0 6 3 5 -6 3 5" nverts="4" verts="0 1 2 3" />
  </state>
  <shader name="light1">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light1">
    <transform matrix="0 -1 0 0 1 0 -0 0 0 0 1 0 -3.2 0.5 1.6 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="0.017453293" strength="6 6 6" use_mis="true" />
    </transform>
  </state>
  <shader name="light2">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light2">
    <transform matrix="0 -1 0 0 1 0 -0 0 0 0 1 0 -1.6 0.5 1.6 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="0.17453293" strength="6 6 6" use_mis="true" />
    </transform>
  </state>
  <shader name="light3">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light3">
    <transform matrix="0 -1 0 0 1 0 -0 0 0 0 1 0 0 0.5 1.6 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="0.52359878" strength="6 6 6" use_mis="true" />
    </transform>
  </state>
  <shader name="light4">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light4">
    <transform matrix="0 -1 0 0 1 0 -0 0 0 0 1 0 1.6 0.5 1.6 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="1.0471976" strength="6 6 6" use_mis="true" />
    </transform>
  </state>
  <shader name="light5">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light5">
    <transform matrix="0 -1 0 0 1 0 -0 0 0 0 1 0 3.2 0.5 1.6 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="3.1415927" strength="6 6 6" use_mis="true" />
    </transform>
  </state>
  <background>
    <background name="bg" strength="0.05" color="1 1 1" />
    <connect from="bg background" to="output surface" />
  </background>
  <state shader="default_background">
    <light light_type="background" use_mis="true" />
  </state>
</cycles>
