<cycles>
  <integrator max_bounce="4" sample_clamp_direct="0" sample_clamp_indirect="0" use_light_tree="true" />
  <transform matrix="1 -0 0 0 0 0.426419 0.904526 0 0 0.904526 -0.426419 0 0 -6.5 3.6 1">
    <camera width="960" height="540" camera_type="perspective" fov="0.785398" />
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
    <mesh P="-3.4 -1.4 0 -2.6 -1.4 0 -2.6 -0.6 0 -3.4 -0.6 0 -3.4 -1.4 0.6 -2.6 -1.4 0.6 -2.6 -0.6 0.6 -3.4 -0.6 0.6" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="-1.4 1.1 0 -0.6 1.1 0 -0.6 1.9 0 -1.4 1.9 0 -1.4 1.1 1.2 -0.6 1.1 1.2 -0.6 1.9 1.2 -1.4 1.9 1.2" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="0.8 -0.9 0 1.6 -0.9 0 1.6 -0.1 0 0.8 -0.1 0 0.8 -0.9 0.8 1.6 -0.9 0.8 1.6 -0.1 0.8 0.8 -0.1 0.8" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="2.6 0.6 0 3.4 0.6 0 3.4 1.4 0 2.6 1.4 0 2.6 0.6 1 3.4 0.6 1 3.4 1.4 1 2.6 1.4 1" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="-2.4 1.6 0 -1.6 1.6 0 -1.6 2.4 0 -2.4 2.4 0 -2.4 1.6 0.4 -1.6 1.6 0.4 -1.6 2.4 0.4 -2.4 2.4 0.4" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <state shader="box">
    <mesh P="-0.2 -2.4 0 0.6 -2.4 0 0.6 -1.6 0 -0.2 -1.6 0 -0.2 -2.4 0.5 0.6 -2.4 0.5 0.6 -1.6 0.5 -0.2 -1.6 0.5" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
  </state>
  <shader name="light1">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light1">
    <transform matrix="0.5547 0.83205 -0 0 -0.821096 0.547397 0.161731 0 0.134568 -0.0897123 0.986835 0 -3.3 -2 2.2 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="0.087266463" strength="5 5 5" use_mis="true" />
    </transform>
  </state>
  <shader name="light2">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light2">
    <transform matrix="0 -0.995893 -0.0905357 0 1 0 0 0 0 -0.0905357 0.995893 0 -1.1 -2 2.2 1">
      <light light_type="area" sizeu="1.2" sizev="0.3" ellipse="false" spread="3.1415927" strength="30 30 30" use_mis="true" />
    </transform>
  </state>
  <shader name="light3">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light3">
    <transform matrix="0.5547 -0.83205 0 0 0.821096 0.547397 0.161731 0 -0.134568 -0.0897123 0.986835 0 1.1 -2 2.2 1">
      <light light_type="area" sizeu="0.5" sizev="0.5" ellipse="true" spread="0.26179939" strength="20 20 20" use_mis="true" />
    </transform>
  </state>
  <shader name="light4">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light4">
    <transform matrix="0.5547 0.83205 -0 0 -0.821096 0.547397 0.161731 0 0.134568 -0.0897123 0.986835 0 3.3 -2 2.2 1">
      <light light_type="area" sizeu="0.3" sizev="0.3" ellipse="false" spread="1.5707963" strength="12 12 12" use_mis="true" />
    </transform>
  </state>
  <shader name="light5">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light5">
    <transform matrix="0 -0.995893 -0.0905357 0 1 0 0 0 0 -0.0905357 0.995893 0 -3.3 0 2.2 1">
      <light light_type="area" sizeu="1" sizev="1" ellipse="true" spread="0.52359878" strength="5 5 5" use_mis="true" />
    </transform>
  </state>
  <shader name="light6">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light6">
    <transform matrix="0.5547 -0.83205 0 0 0.821096 0.547397 0.161731 0 -0.134568 -0.0897123 0.986835 0 -1.1 0 2.2 1">
      <light light_type="area" sizeu="0.8" sizev="0.4" ellipse="false" spread="0.17453293" strength="30 30 30" use_mis="true" />
    </transform>
  </state>
  <shader name="light7">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light7">
    <transform matrix="0.5547 0.83205 -0 0 -0.821096 0.547397 0.161731 0 0.134568 -0.0897123 0.986835 0 1.1 0 2.2 1">
      <light light_type="area" sizeu="0.6" sizev="0.6" ellipse="false" spread="3.1415927" strength="20 20 20" use_mis="true" />
    </transform>
  </state>
  <shader name="light8">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light8">
    <transform matrix="0 -0.995893 -0.0905357 0 1 0 0 0 0 -0.0905357 0.995893 0 3.3 0 2.2 1">
      <light light_type="area" sizeu="1.2" sizev="0.3" ellipse="false" spread="0.78539816" strength="12 12 12" use_mis="true" />
    </transform>
  </state>
  <shader name="light9">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light9">
    <transform matrix="0.5547 -0.83205 0 0 0.821096 0.547397 0.161731 0 -0.134568 -0.0897123 0.986835 0 -3.3 2 2.2 1">
      <light light_type="area" sizeu="0.5" sizev="0.5" ellipse="true" spread="0.34906585" strength="5 5 5" use_mis="true" />
    </transform>
  </state>
  <shader name="light10">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light10">
    <transform matrix="0.5547 0.83205 -0 0 -0.821096 0.547397 0.161731 0 0.134568 -0.0897123 0.986835 0 -1.1 2 2.2 1">
      <light light_type="area" sizeu="0.3" sizev="0.3" ellipse="false" spread="1.0471976" strength="30 30 30" use_mis="true" />
    </transform>
  </state>
  <shader name="light11">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light11">
    <transform matrix="0 -0.995893 -0.0905357 0 1 0 0 0 0 -0.0905357 0.995893 0 1.1 2 2.2 1">
      <light light_type="area" sizeu="1" sizev="1" ellipse="true" spread="0.13962634" strength="20 20 20" use_mis="true" />
    </transform>
  </state>
  <shader name="light12">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light12">
    <transform matrix="0.5547 -0.83205 0 0 0.821096 0.547397 0.161731 0 -0.134568 -0.0897123 0.986835 0 3.3 2 2.2 1">
      <light light_type="area" sizeu="0.8" sizev="0.4" ellipse="false" spread="2.0943951" strength="12 12 12" use_mis="true" />
    </transform>
  </state>
</cycles>
