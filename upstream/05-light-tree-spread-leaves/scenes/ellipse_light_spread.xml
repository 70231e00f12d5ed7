<cycles>
  <integrator max_bounce="4" sample_clamp_direct="0" sample_clamp_indirect="0" use_light_tree="true" />
  <transform matrix="1 -0 0 0 0 0.406138 0.913812 0 0 0.913812 -0.406138 0 0 -5.5 3.2 1">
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
  <shader name="box">
    <diffuse_bsdf name="bsdf" color="0.5 0.55 0.6" />
    <connect from="bsdf bsdf" to="output surface" />
  </shader>
  <state shader="box">
    <mesh P="-2.6 -0.5 0 -1.8 -0.5 0 -1.8 0.3 0 -2.6 0.3 0 -2.6 -0.5 0.8 -1.8 -0.5 0.8 -1.8 0.3 0.8 -2.6 0.3 0.8" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="0.4 0.6 0 1.2 0.6 0 1.2 1.4 0 0.4 1.4 0 0.4 0.6 1.4 1.2 0.6 1.4 1.2 1.4 1.4 0.4 1.4 1.4" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="2.2 -1.2 0 2.8 -1.2 0 2.8 -0.6 0 2.2 -0.6 0 2.2 -1.2 0.5 2.8 -1.2 0.5 2.8 -0.6 0.5 2.2 -0.6 0.5" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <shader name="light1">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light1">
    <transform matrix="0.847998 -0.529999 0 0 0.495868 0.793388 0.353058 0 -0.18712 -0.299392 0.935601 0 -2 -1 2.5 1">
      <light light_type="area" sizeu="0.5" sizev="0.5" ellipse="true" spread="0.087266463" strength="12 12 12" use_mis="true" />
    </transform>
  </state>
  <shader name="light2">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light2">
    <transform matrix="0.98387 -0.178885 0 0 0.166131 0.913721 0.370828 0 -0.0663358 -0.364847 0.928701 0 0 -1.5 2.8 1">
      <light light_type="area" sizeu="1.2" sizev="0.4" ellipse="true" spread="0.34906585" strength="12 12 12" use_mis="true" />
    </transform>
  </state>
  <shader name="light3">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light3">
    <transform matrix="0.995037 -0.0995037 0 0 0.0194211 0.194211 0.980767 0 -0.09759 -0.9759 0.19518 0 1.5 -2 2.5 1">
      <light light_type="area" sizeu="0.8" sizev="0.8" ellipse="true" spread="0.78539816" strength="20 20 20" use_mis="true" />
    </transform>
  </state>
  <shader name="light4">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light4">
    <transform matrix="0.995037 0.0995037 -0 0 -0.0231125 0.231125 0.97265 0 0.0967823 -0.967823 0.232277 0 -1 -2 2.2 1">
      <light light_type="area" sizeu="0.3" sizev="0.3" ellipse="true" spread="1.5707963" strength="20 20 20" use_mis="true" />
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
