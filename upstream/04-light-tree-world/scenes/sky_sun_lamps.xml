<cycles>
  <integrator max_bounce="2" max_diffuse_bounce="2" max_glossy_bounce="2" max_transmission_bounce="2" max_volume_bounce="0" transparent_max_bounce="2" use_adaptive_sampling="false" filter_glossy="0.0" />
  <film filter_width="1.5" />
  <transform matrix="1.0 -0.0 -0.0 0.0 0.0 0.32432432432432434 0.9459459459459459 0.0 0.0 0.9459459459459459 -0.32432432432432434 0.0 0.0 -7.0 3.2 1.0">
    <camera type="perspective" fov="0.8726646259971648" width="960" height="540" nearclip="0.1" farclip="100.0" />
  </transform>
  <shader name="floor">
    <diffuse_bsdf name="d" color="0.6 0.6 0.6" />
    <connect from="d bsdf" to="output surface" />
  </shader>
  <shader name="wall">
    <diffuse_bsdf name="d" color="0.7 0.55 0.4" />
    <connect from="d bsdf" to="output surface" />
  </shader>
  <shader name="glossy">
    <glossy_bsdf name="g" color="0.8 0.8 0.8" roughness="0.25" />
    <connect from="g bsdf" to="output surface" />
  </shader>
  <state shader="floor" interpolation="flat">
    <mesh P="-6 -6 0 6 -6 0 6 6 0 -6 6 0" nverts="4" verts="0 1 2 3" />
  </state>
  <state shader="wall" interpolation="flat">
    <mesh P="-6 3 0 6 3 0 6 3 5 -6 3 5" nverts="4" verts="0 1 2 3" />
  </state>
  <transform matrix="0.7 0.0 0.0 0.0 0.0 0.7 0.0 0.0 0.0 0.0 1.4 0.0 -2.2 0.5 1.4 1.0">
    <state shader="wall" interpolation="flat">
      <mesh P="-1 -1 -1 1 -1 -1 1 1 -1 -1 1 -1 -1 -1 1 1 -1 1 1 1 1 -1 1 1" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
    </state>
  </transform>
  <transform matrix="0.9 0.0 0.0 0.0 0.0 0.9 0.0 0.0 0.0 0.0 0.9 0.0 0.0 1.0 0.9 1.0">
    <state shader="glossy" interpolation="flat">
      <mesh P="-1 -1 -1 1 -1 -1 1 1 -1 -1 1 -1 -1 -1 1 1 -1 1 1 1 1 -1 1 1" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
    </state>
  </transform>
  <transform matrix="0.6 0.0 0.0 0.0 0.0 0.6 0.0 0.0 0.0 0.0 2.0 0.0 2.2 0.2 2.0 1.0">
    <state shader="floor" interpolation="flat">
      <mesh P="-1 -1 -1 1 -1 -1 1 1 -1 -1 1 -1 -1 -1 1 1 -1 1 1 1 1 -1 1 1" nverts="4 4 4 4 4 4" verts="0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7" />
    </state>
  </transform>
  <shader name="lamp">
    <emission name="e" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="e emission" to="output surface" />
  </shader>
  <state shader="lamp">
    <transform matrix="1.0 -0.0 0.0 0.0 0.0 1.0 0.0 0.0 -0.0 -0.0 1.0 0.0 -1.5 2.0 1.2 1.0">
  <light light_type="point" strength="60.0 45.0 30.0" use_mis="true" radius="0.1" />
  </transform>
  </state>
  <state shader="lamp">
    <transform matrix="0.9284766908852593 0.0 -0.3713906763541037 0.0 0.18074256993863336 0.8735890880367281 0.4518564248465834 0.0 0.3244428422615251 -0.4866642633922876 0.8111071056538127 0.0 2.5 -2.5 3.5 1.0">
  <light light_type="spot" strength="300.0 280.0 250.0" use_mis="true" radius="0.1" angle="0.6108652381980153" smooth="0.3" />
  </transform>
  </state>
  <state shader="lamp">
    <transform matrix="1.0 -0.0 0.0 0.0 0.0 1.0 0.0 0.0 -0.0 -0.0 1.0 0.0 0.9 -0.2 0.4 1.0">
  <light light_type="point" strength="8.0 8.0 10.0" use_mis="true" radius="0.05" />
  </transform>
  </state>
  <background>
    <texture_coordinate name="coord" />
    <sky_texture name="sky" sky_type="single_scattering" sun_disc="true" sun_size="0.03490658503988659" sun_elevation="0.20943951023931956" sun_rotation="3.490658503988659" sun_intensity="1.0" />
    <background name="bg" strength="0.02" />
    <connect from="coord generated" to="sky vector" />
    <connect from="sky color" to="bg color" />
    <connect from="bg background" to="output surface" />
  </background>
  <state shader="default_background">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0">
  <light light_type="background" use_mis="true" map_resolution="0" />
  </transform>
  </state>
</cycles>
