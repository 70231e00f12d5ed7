<cycles>
  <integrator min_bounce="0" max_bounce="4" max_diffuse_bounce="2" max_glossy_bounce="2" max_transmission_bounce="2" max_volume_bounce="0" transparent_min_bounce="0" transparent_max_bounce="4" volume_max_steps="1024" volume_step_rate="1.0" caustics_reflective="true" caustics_refractive="true" filter_glossy="1.0" sample_clamp_direct="0.0" sample_clamp_indirect="10.0" use_light_tree="true" light_sampling_threshold="0.009999999776482582" use_adaptive_sampling="false" adaptive_threshold="0.009999999776482582" adaptive_min_samples="0" seed="0" sampling_pattern="blue_noise_pure" scrambling_distance="1.0" ao_bounces="0" ao_factor="0.0" ao_additive_factor="0.0" ao_distance="10.0" />
  <film exposure="1.0" filter_type="blackman_harris" filter_width="1.5" use_approximate_shadow_catcher="true" mist_start="5.0" mist_depth="25.0" mist_falloff="2.0" />
  <transform matrix="0.7305268546457375 0.682883968651632 -4.853519831435953e-08 0.0 -0.09662196224120201 0.10336306887971397 0.9899395296705892 0.0 -0.676013849172324 0.7231773967819826 -0.14149108986382608 0.0 2.799999952316284 -3.5999999046325684 2.200000047683716 1.0">
    <camera width="720" height="540" nearclip="0.10000000149011612" farclip="1000.0" camera_type="perspective" fov="1.4017088157689004" aperturesize="0.0" blades="0" bladesrotation="0.0" focaldistance="0.0" aperture_ratio="1.0" />
  </transform>
  <shader name="material/Floor" emission_sampling_method="auto" use_transparent_shadow="true" use_bump_map_correction="true" volume_sampling_method="multiple_importance" volume_interpolation_method="linear" volume_step_rate="1.0" displacement_method="bump" pass_id="0">
    <principled_bsdf name="Principled_BSDF" distribution="multi_ggx" subsurface_method="random_walk" metallic="0.0" roughness="0.699999988079071" ior="1.5" alpha="1.0" normal="0.0 0.0 0.0" diffuse_roughness="0.0" subsurface_weight="0.0" subsurface_radius="1.0 0.20000000298023224 0.10000000149011612" subsurface_scale="0.05000000074505806" subsurface_anisotropy="0.0" specular_ior_level="0.5" specular_tint="1.0 1.0 1.0" anisotropic="0.0" anisotropic_rotation="0.0" tangent="0.0 0.0 0.0" transmission_weight="0.0" coat_weight="0.0" coat_roughness="0.029999999329447746" coat_ior="1.5" coat_tint="1.0 1.0 1.0" coat_normal="0.0 0.0 0.0" sheen_weight="0.0" sheen_roughness="0.5" sheen_tint="1.0 1.0 1.0" emission_color="1.0 1.0 1.0" emission_strength="0.0" thin_film_thickness="0.0" thin_film_ior="1.3300000429153442" />
    <checker_texture name="Checker_Texture" tex_mapping.type="point" color1="0.800000011920929 0.800000011920929 0.75" color2="0.25 0.25 0.25" scale="5.0" />
    <mapping name="Mapping" mapping_type="point" location="0.0 0.0 0.0" rotation="0.0 0.0 0.0" scale="6.0 6.0 1.0" />
    <texture_coordinate name="Texture_Coordinate" from_dupli="false" />
    <connect from="Texture_Coordinate UV" to="Mapping vector" />
    <connect from="Mapping vector" to="Checker_Texture vector" />
    <connect from="Checker_Texture color" to="Principled_BSDF base_color" />
    <connect from="Principled_BSDF BSDF" to="output surface" />
  </shader>
  <transform matrix="1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0">
    <object name="Floor.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Floor.0.flat" interpolation="flat" shader="material/Floor">
      <mesh P="-6.0 -6.0 0.0 6.0 -6.0 0.0 6.0 6.0 0.0 -6.0 6.0 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <shader name="material/Wall" emission_sampling_method="auto" use_transparent_shadow="true" use_bump_map_correction="true" volume_sampling_method="multiple_importance" volume_interpolation_method="linear" volume_step_rate="1.0" displacement_method="bump" pass_id="0">
    <diffuse_bsdf name="Diffuse_BSDF" color="0.699999988079071 0.550000011920929 0.4000000059604645" roughness="0.0" normal="0.0 0.0 0.0" />
    <connect from="Diffuse_BSDF BSDF" to="output surface" />
  </shader>
  <transform matrix="1.0 0.0 0.0 0.0 0.0 -4.371138828673793e-08 1.0 0.0 0.0 -1.0 -4.371138828673793e-08 0.0 0.0 3.0 2.5 1.0">
    <object name="Wall.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Wall.0.flat" interpolation="flat" shader="material/Wall">
      <mesh P="-6.0 -2.5 0.0 6.0 -2.5 0.0 6.0 2.5 0.0 -6.0 2.5 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <shader name="material/Clay" emission_sampling_method="auto" use_transparent_shadow="true" use_bump_map_correction="true" volume_sampling_method="multiple_importance" volume_interpolation_method="linear" volume_step_rate="1.0" displacement_method="bump" pass_id="0">
    <principled_bsdf name="Principled_BSDF" distribution="multi_ggx" subsurface_method="random_walk" base_color="0.699999988079071 0.30000001192092896 0.25" metallic="0.0" roughness="0.6000000238418579" ior="1.5" alpha="1.0" normal="0.0 0.0 0.0" diffuse_roughness="0.0" subsurface_weight="0.0" subsurface_radius="1.0 0.20000000298023224 0.10000000149011612" subsurface_scale="0.05000000074505806" subsurface_anisotropy="0.0" specular_ior_level="0.5" specular_tint="1.0 1.0 1.0" anisotropic="0.0" anisotropic_rotation="0.0" tangent="0.0 0.0 0.0" transmission_weight="0.0" coat_weight="0.0" coat_roughness="0.029999999329447746" coat_ior="1.5" coat_tint="1.0 1.0 1.0" coat_normal="0.0 0.0 0.0" sheen_weight="0.0" sheen_roughness="0.5" sheen_tint="1.0 1.0 1.0" emission_color="1.0 1.0 1.0" emission_strength="0.0" thin_film_thickness="0.0" thin_film_ior="1.3300000429153442" />
    <connect from="Principled_BSDF BSDF" to="output surface" />
  </shader>
  <transform matrix="0.699999988079071 0.0 0.0 0.0 0.0 0.699999988079071 0.0 0.0 0.0 0.0 1.399999976158142 0.0 -2.200000047683716 0.5 1.399999976158142 1.0">
    <object name="Block.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Block.0.flat" interpolation="flat" shader="material/Clay">
      <mesh P="-0.5 -0.5 -0.5 -0.5 -0.5 0.5 -0.5 0.5 -0.5 -0.5 0.5 0.5 0.5 -0.5 -0.5 0.5 -0.5 0.5 0.5 0.5 -0.5 0.5 0.5 0.5" nverts="3 3 3 3 3 3 3 3 3 3 3 3" verts="0 1 3 0 3 2 2 3 7 2 7 6 6 7 5 6 5 4 4 5 1 4 1 0 2 6 4 2 4 0 7 3 1 7 1 5" />
    </state>
  </transform>
  <shader name="material/Coated" emission_sampling_method="auto" use_transparent_shadow="true" use_bump_map_correction="true" volume_sampling_method="multiple_importance" volume_interpolation_method="linear" volume_step_rate="1.0" displacement_method="bump" pass_id="0">
    <mix_closure name="Mix_Shader" fac="0.30000001192092896" />
    <diffuse_bsdf name="Diffuse_BSDF" color="0.20000000298023224 0.3499999940395355 0.6000000238418579" roughness="0.0" normal="0.0 0.0 0.0" />
    <glossy_bsdf name="Glossy_BSDF" distribution="ggx" color="0.800000011920929 0.800000011920929 0.800000011920929" roughness="0.3499999940395355" anisotropy="0.0" rotation="0.0" normal="0.0 0.0 0.0" tangent="0.0 0.0 0.0" />
    <connect from="Diffuse_BSDF BSDF" to="Mix_Shader closure1" />
    <connect from="Glossy_BSDF BSDF" to="Mix_Shader closure2" />
    <connect from="Mix_Shader closure" to="output surface" />
  </shader>
  <transform matrix="0.8999999761581421 0.0 0.0 0.0 0.0 0.8999999761581421 0.0 0.0 0.0 0.0 0.8999999761581421 0.0 0.0 1.0 0.8999999761581421 1.0">
    <object name="Coated.0.smooth" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Coated.0.smooth" interpolation="smooth" shader="material/Coated">
      <mesh P="-0.3499999940395355 -0.3499999940395355 -0.5 -0.3499999940395355 -0.5 -0.3499999940395355 -0.5 -0.3499999940395355 -0.3499999940395355 -0.3500000238418579 -0.3500000238418579 -0.41213205456733704 -0.3500000238418579 -0.41213205456733704 -0.3500000238418579 -0.41213205456733704 -0.3500000238418579 -0.3500000238418579 -0.3499999940395355 -0.5 0.3499999940395355 -0.3499999940395355 -0.3499999940395355 0.5 -0.5 -0.3499999940395355 0.3499999940395355 -0.3500000238418579 -0.41213205456733704 0.3500000238418579 -0.3500000238418579 -0.3500000238418579 0.41213205456733704 -0.41213205456733704 -0.3500000238418579 0.3500000238418579 -0.3499999940395355 0.3499999940395355 -0.5 -0.5 0.3499999940395355 -0.3499999940395355 -0.3499999940395355 0.5 -0.3499999940395355 -0.3500000238418579 0.3500000238418579 -0.41213205456733704 -0.41213205456733704 0.3500000238418579 -0.3500000238418579 -0.3500000238418579 0.41213205456733704 -0.3500000238418579 -0.3499999940395355 0.3499999940395355 0.5 -0.3499999940395355 0.5 0.3499999940395355 -0.5 0.3499999940395355 0.3499999940395355 -0.3500000238418579 0.3500000238418579 0.41213205456733704 -0.3500000238418579 0.41213205456733704 0.3500000238418579 -0.41213205456733704 0.3500000238418579 0.3500000238418579 0.3499999940395355 -0.3499999940395355 -0.5 0.5 -0.3499999940395355 -0.3499999940395355 0.3499999940395355 -0.5 -0.3499999940395355 0.3500000238418579 -0.3500000238418579 -0.41213205456733704 0.41213205456733704 -0.3500000238418579 -0.3500000238418579 0.3500000238418579 -0.41213205456733704 -0.3500000238418579 0.3499999940395355 -0.3499999940395355 0.5 0.3499999940395355 -0.5 0.3499999940395355 0.5 -0.3499999940395355 0.3499999940395355 0.3500000238418579 -0.3500000238418579 0.41213205456733704 0.3500000238418579 -0.41213205456733704 0.3500000238418579 0.41213205456733704 -0.3500000238418579 0.3500000238418579 0.3499999940395355 0.3499999940395355 -0.5 0.3499999940395355 0.5 -0.3499999940395355 0.5 0.3499999940395355 -0.3499999940395355 0.3500000238418579 0.3500000238418579 -0.41213205456733704 0.3500000238418579 0.41213205456733704 -0.3500000238418579 0.41213205456733704 0.3500000238418579 -0.3500000238418579 0.3499999940395355 0.3499999940395355 0.5 0.5 0.3499999940395355 0.3499999940395355 0.3499999940395355 0.5 0.3499999940395355 0.3500000238418579 0.3500000238418579 0.41213205456733704 0.41213205456733704 0.3500000238418579 0.3500000238418579 0.3500000238418579 0.41213205456733704 0.3500000238418579" nverts="3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3 3" verts="26 31 6 26 6 1 38 43 32 38 32 25 42 18 7 42 7 30 2 8 20 2 20 13 14 19 44 14 44 37 3 4 5 9 10 11 15 16 17 21 22 23 27 28 29 33 34 35 39 40 41 45 46 47 12 0 3 12 3 15 15 3 5 15 5 16 16 5 2 16 2 13 1 6 9 1 9 4 4 9 11 4 11 5 5 11 8 5 8 2 7 18 21 7 21 10 10 21 23 10 23 11 11 23 20 11 20 8 19 14 17 19 17 22 22 17 16 22 16 23 23 16 13 23 13 20 36 12 15 36 15 39 39 15 17 39 17 40 40 17 14 40 14 37 18 42 45 18 45 21 21 45 47 21 47 22 22 47 44 22 44 19 43 38 41 43 41 46 46 41 40 46 40 47 47 40 37 47 37 44 24 36 39 24 39 27 27 39 41 27 41 28 28 41 38 28 38 25 42 30 33 42 33 45 45 33 35 45 35 46 46 35 32 46 32 43 31 26 29 31 29 34 34 29 28 34 28 35 35 28 25 35 25 32 0 24 27 0 27 3 3 27 29 3 29 4 4 29 26 4 26 1 30 7 10 30 10 33 33 10 9 33 9 34 34 9 6 34 6 31 12 36 24 12 24 0" N="-0.5773501396179199 -0.5773501992225647 -0.577350378036499 -0.5773502588272095 -0.577350378036499 -0.5773501992225647 -0.577350378036499 -0.5773501992225647 -0.5773502588272095 -0.6041673421859741 -0.6041672825813293 -0.5195803046226501 -0.6041672825813293 -0.5195803046226501 -0.6041673421859741 -0.5195803046226501 -0.6041673421859741 -0.6041672825813293 -0.5773502588272095 -0.577350378036499 0.5773501992225647 -0.5773501992225647 -0.5773502588272095 0.577350378036499 -0.577350378036499 -0.5773501992225647 0.5773502588272095 -0.6041672825813293 -0.5195803046226501 0.6041673421859741 -0.6041673421859741 -0.6041672825813293 0.5195803046226501 -0.5195803046226501 -0.6041673421859741 0.6041672825813293 -0.5773501396179199 0.5773501992225647 -0.577350378036499 -0.577350378036499 0.5773501992225647 -0.5773502588272095 -0.5773502588272095 0.577350378036499 -0.5773501992225647 -0.6041673421859741 0.6041672825813293 -0.5195803046226501 -0.5195803046226501 0.6041673421859741 -0.6041672825813293 -0.6041672825813293 0.5195803046226501 -0.6041673421859741 -0.5773501992225647 0.5773502588272095 0.577350378036499 -0.5773502588272095 0.577350378036499 0.5773501992225647 -0.577350378036499 0.5773501992225647 0.5773502588272095 -0.6041673421859741 0.6041672825813293 0.5195803046226501 -0.6041672825813293 0.5195803046226501 0.6041673421859741 -0.5195803046226501 0.6041673421859741 0.6041672825813293 0.5773501396179199 -0.5773501992225647 -0.577350378036499 0.577350378036499 -0.5773501992225647 -0.5773502588272095 0.5773502588272095 -0.577350378036499 -0.5773501992225647 0.6041673421859741 -0.6041672825813293 -0.5195803046226501 0.5195803046226501 -0.6041673421859741 -0.6041672825813293 0.6041672825813293 -0.5195803046226501 -0.6041673421859741 0.5773501992225647 -0.5773502588272095 0.577350378036499 0.5773502588272095 -0.577350378036499 0.5773501992225647 0.577350378036499 -0.5773501992225647 0.5773502588272095 0.6041673421859741 -0.6041672825813293 0.5195803046226501 0.6041672825813293 -0.5195803046226501 0.6041673421859741 0.5195803046226501 -0.6041673421859741 0.6041672825813293 0.5773501396179199 0.5773501992225647 -0.577350378036499 0.5773502588272095 0.577350378036499 -0.5773501992225647 0.577350378036499 0.5773501992225647 -0.5773502588272095 0.6041674017906189 0.6041672825813293 -0.5195803046226501 0.6041672825813293 0.5195803046226501 -0.6041673421859741 0.5195803046226501 0.6041673421859741 -0.6041672825813293 0.5773501992225647 0.5773502588272095 0.577350378036499 0.577350378036499 0.5773501992225647 0.5773502588272095 0.5773502588272095 0.577350378036499 0.5773501992225647 0.6041674017906189 0.6041672825813293 0.5195803046226501 0.5195803046226501 0.6041673421859741 0.6041672825813293 0.6041672825813293 0.5195803046226501 0.6041673421859741" />
    </state>
  </transform>
  <shader name="material/Stone" emission_sampling_method="auto" use_transparent_shadow="true" use_bump_map_correction="true" volume_sampling_method="multiple_importance" volume_interpolation_method="linear" volume_step_rate="1.0" displacement_method="bump" pass_id="0">
    <principled_bsdf name="Principled_BSDF" distribution="multi_ggx" subsurface_method="random_walk" base_color="0.6000000238418579 0.6000000238418579 0.6000000238418579" metallic="0.0" roughness="0.4000000059604645" ior="1.5" alpha="1.0" normal="0.0 0.0 0.0" diffuse_roughness="0.0" subsurface_weight="0.0" subsurface_radius="1.0 0.20000000298023224 0.10000000149011612" subsurface_scale="0.05000000074505806" subsurface_anisotropy="0.0" specular_ior_level="0.5" specular_tint="1.0 1.0 1.0" anisotropic="0.0" anisotropic_rotation="0.0" tangent="0.0 0.0 0.0" transmission_weight="0.0" coat_weight="0.0" coat_roughness="0.029999999329447746" coat_ior="1.5" coat_tint="1.0 1.0 1.0" coat_normal="0.0 0.0 0.0" sheen_weight="0.0" sheen_roughness="0.5" sheen_tint="1.0 1.0 1.0" emission_color="1.0 1.0 1.0" emission_strength="0.0" thin_film_thickness="0.0" thin_film_ior="1.3300000429153442" />
    <connect from="Principled_BSDF BSDF" to="output surface" />
  </shader>
  <transform matrix="0.6000000238418579 0.0 0.0 0.0 0.0 0.6000000238418579 0.0 0.0 0.0 0.0 2.0 0.0 2.200000047683716 0.20000000298023224 2.0 1.0">
    <object name="Pillar.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Pillar.0.flat" interpolation="flat" shader="material/Stone">
      <mesh P="-0.5 -0.5 -0.5 -0.5 -0.5 0.5 -0.5 0.5 -0.5 -0.5 0.5 0.5 0.5 -0.5 -0.5 0.5 -0.5 0.5 0.5 0.5 -0.5 0.5 0.5 0.5" nverts="3 3 3 3 3 3 3 3 3 3 3 3" verts="0 1 3 0 3 2 2 3 7 2 7 6 6 7 5 6 5 4 4 5 1 4 1 0 2 6 4 2 4 0 7 3 1 7 1 5" />
    </state>
  </transform>
  <shader name="material/Interior" emission_sampling_method="auto" use_transparent_shadow="true" use_bump_map_correction="true" volume_sampling_method="multiple_importance" volume_interpolation_method="linear" volume_step_rate="1.0" displacement_method="bump" pass_id="0">
    <diffuse_bsdf name="Diffuse_BSDF" color="0.75 0.7200000286102295 0.6800000071525574" roughness="0.0" normal="0.0 0.0 0.0" />
    <connect from="Diffuse_BSDF BSDF" to="output surface" />
  </shader>
  <transform matrix="1.0 0.0 0.0 0.0 0.0 -1.0 -8.742277657347586e-08 0.0 0.0 8.742277657347586e-08 -1.0 0.0 0.0 -0.5 4.0 1.0">
    <object name="Ceiling.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Ceiling.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-4.0 -3.5 0.0 4.0 -3.5 0.0 4.0 3.5 0.0 -4.0 3.5 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <transform matrix="-4.371138828673793e-08 0.0 1.0 0.0 0.0 1.0 0.0 0.0 -1.0 0.0 -4.371138828673793e-08 0.0 4.0 -0.5 2.0 1.0">
    <object name="Right.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Right.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-2.0 -3.5 0.0 2.0 -3.5 0.0 2.0 3.5 0.0 -2.0 3.5 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <transform matrix="1.0 0.0 0.0 0.0 0.0 -4.371138828673793e-08 -1.0 0.0 0.0 1.0 -4.371138828673793e-08 0.0 0.0 -4.0 2.0 1.0">
    <object name="Front.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Front.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-4.0 -2.0 0.0 4.0 -2.0 0.0 4.0 2.0 0.0 -4.0 2.0 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <transform matrix="-4.371138828673793e-08 0.0 -1.0 0.0 0.0 1.0 0.0 0.0 1.0 0.0 -4.371138828673793e-08 0.0 -4.0 -0.5 0.5 1.0">
    <object name="Left.low.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Left.low.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-0.5 -3.5 0.0 0.5 -3.5 0.0 0.5 3.5 0.0 -0.5 3.5 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <transform matrix="-4.371138828673793e-08 0.0 -1.0 0.0 0.0 1.0 0.0 0.0 1.0 0.0 -4.371138828673793e-08 0.0 -4.0 -0.5 3.5 1.0">
    <object name="Left.high.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Left.high.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-0.5 -3.5 0.0 0.5 -3.5 0.0 0.5 3.5 0.0 -0.5 3.5 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <transform matrix="-4.371138828673793e-08 0.0 -1.0 0.0 0.0 1.0 0.0 0.0 1.0 0.0 -4.371138828673793e-08 0.0 -4.0 -2.5 2.0 1.0">
    <object name="Left.front.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Left.front.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-1.0 -1.5 0.0 1.0 -1.5 0.0 1.0 1.5 0.0 -1.0 1.5 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <transform matrix="-4.371138828673793e-08 0.0 -1.0 0.0 0.0 1.0 0.0 0.0 1.0 0.0 -4.371138828673793e-08 0.0 -4.0 2.25 2.0 1.0">
    <object name="Left.back.0.flat" visibility="255" use_holdout="false" is_shadow_catcher="false" shadow_terminator_shading_offset="0.0" shadow_terminator_geometry_offset="0.10000000149011612" ao_distance="0.0" is_caustics_caster="false" is_caustics_receiver="false" pass_id="0" color="1.0 1.0 1.0" alpha="1.0" />
    <state object="Left.back.0.flat" interpolation="flat" shader="material/Interior">
      <mesh P="-1.0 -0.75 0.0 1.0 -0.75 0.0 1.0 0.75 0.0 -1.0 0.75 0.0" nverts="3 3" verts="0 1 2 0 2 3" UV="0.0 0.0 1.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0 0.0 1.0" />
    </state>
  </transform>
  <shader name="light/Window">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Window">
    <transform matrix="-4.371138828673793e-08 0.0 1.0 0.0 0.0 1.0 0.0 0.0 -1.0 0.0 -4.371138828673793e-08 0.0 -4.019999980926514 0.25 2.0 1.0">
  <light light_type="area" sizeu="2.0" sizev="2.5" ellipse="false" spread="3.1415927410125732" strength="100.0 100.0 100.0" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" is_portal="true" />
  </transform>
  </state>
  <shader name="light/Lamp">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Lamp">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 2.5 2.0 3.200000047683716 1.0">
  <light light_type="point" is_sphere="false" strength="60.0 45.0 30.0" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" radius="0.15000000596046448" />
  </transform>
  </state>
  <shader name="light/Spot.table">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Spot.table">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 1.0 3.9000000953674316 1.0">
  <light light_type="spot" is_sphere="false" strength="120.0 120.0 120.0" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" radius="0.05000000074505806" angle="0.8726646304130554" smooth="0.5" />
  </transform>
  </state>
  <background visibility="31" transparent="false" transparent_glass="false" transparent_roughness_threshold="0.0" use_shader="true">
    <background_shader name="Background" strength="2.0" />
    <sky_texture name="Sky_Texture" sky_type="hosek_wilkie" turbidity="3.0" ground_albedo="0.30000001192092896" sun_disc="true" sun_size="0.009512044489383698" sun_intensity="1.0" sun_elevation="0.2617993950843811" sun_rotation="0.0" altitude="0.0" air_density="1.0" ozone_density="1.0" sun_direction="-0.8664485862372593 0.10830607327965741 0.4873773095848804" tex_mapping.type="point" aerosol_density="1.0" />
    <texture_coordinate name="Texture_Coordinate" from_dupli="false" />
    <connect from="Texture_Coordinate generated" to="Sky_Texture vector" />
    <connect from="Sky_Texture color" to="Background color" />
    <connect from="Background background" to="output surface" />
  </background>
  <state shader="default_background">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0">
  <light light_type="background" map_resolution="0" use_mis="true" max_bounces="1024" use_caustics="false" />
  </transform>
  </state>
</cycles>
