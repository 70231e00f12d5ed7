<cycles>
  <!-- valid.xml with one change: An infinite light radius. -->
  <integrator sampling_pattern="tabulated_sobol" />
  <transform translate="0 -3 1" rotate="-70 1 0 0">
    <camera width="160" height="120" camera_type="perspective" fov="0.8" />
  </transform>
  <background>
    <background name="bg" strength="0.1" color="1 1 1" />
    <connect from="bg background" to="output surface" />
  </background>
  <shader name="floor">
    <diffuse_bsdf name="bsdf" color="0.6 0.6 0.6" />
    <connect from="bsdf bsdf" to="output surface" />
  </shader>
  <state shader="floor">
    <transform translate="0 0 0">
      <mesh P="-2 -2 0 2 -2 0 2 2 0 -2 2 0" nverts="4" verts="0 1 2 3" />
    </transform>
  </state>
  <shader name="lamp">
    <emission name="emission" color="1 1 1" strength="1" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="lamp">
    <transform translate="0 0 1.5">
      <light light_type="point" strength="20 20 20" radius="inf" />
    </transform>
  </state>
</cycles>
