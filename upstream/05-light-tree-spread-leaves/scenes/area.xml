<cycles>
  <integrator min_bounce="0" max_bounce="4" max_diffuse_bounce="2" max_glossy_bounce="2" max_transmission_bounce="2" max_volume_bounce="0" transparent_min_bounce="0" transparent_max_bounce="4" volume_max_steps="1024" volume_step_rate="1.0" caustics_reflective="true" caustics_refractive="true" filter_glossy="1.0" sample_clamp_direct="0.0" sample_clamp_indirect="10.0" use_light_tree="true" light_sampling_threshold="0.009999999776482582" use_adaptive_sampling="false" adaptive_threshold="0.009999999776482582" adaptive_min_samples="0" seed="0" sampling_pattern="blue_noise_pure" scrambling_distance="1.0" ao_bounces="0" ao_factor="0.0" ao_additive_factor="0.0" ao_distance="10.0" />
  <film exposure="1.0" filter_type="blackman_harris" filter_width="1.5" use_approximate_shadow_catcher="true" mist_start="5.0" mist_depth="25.0" mist_falloff="2.0" />
  <transform matrix="1.0 0.0 0.0 0.0 0.0 0.3243242747989168 0.9459459629260843 0.0 0.0 0.9459459629260843 -0.3243242747989168 0.0 0.0 -7.0 3.200000047683716 1.0">
    <camera width="720" height="540" nearclip="0.10000000149011612" farclip="1000.0" camera_type="perspective" fov="0.7984415391505051" aperturesize="0.0" blades="0" bladesrotation="0.0" focaldistance="0.0" aperture_ratio="1.0" />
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
  <shader name="light/Area.square">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Area.square">
    <transform matrix="0.9210609793663025 0.0 0.3894183337688446 0.0 -0.11508099734783173 0.9553365111351013 0.2721921503543854 0.0 -0.3720255494117737 -0.29552021622657776 0.8799231648445129 0.0 -2.5 -1.0 3.5 1.0">
  <light light_type="area" sizeu="1.0" sizev="1.0" ellipse="false" spread="3.1415927410125732" strength="300.0 300.0 300.0" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" is_portal="false" />
  </transform>
  </state>
  <shader name="light/Area.rect">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Area.rect">
    <transform matrix="0.8775825500488281 0.0 -0.4794255495071411 0.0 0.22984884679317474 0.8775825500488281 0.4207354784011841 0.0 0.4207354784011841 -0.4794255495071411 0.7701511383056641 0.0 2.5 -1.5 3.0 1.0">
  <light light_type="area" sizeu="2.0" sizev="0.5" ellipse="false" spread="3.1415927410125732" strength="250.0 212.50000596046448 174.99999701976776" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" is_portal="false" />
  </transform>
  </state>
  <shader name="light/Area.disk">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Area.disk">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 0.9800665974617004 0.19866932928562164 0.0 0.0 -0.19866932928562164 0.9800665974617004 0.0 0.0 -2.0 4.5 1.0">
  <light light_type="area" sizeu="1.0" sizev="1.0" ellipse="true" spread="1.0471975803375244" strength="200.0 200.0 200.0" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" is_portal="false" />
  </transform>
  </state>
  <shader name="light/Area.ellipse">
    <emission name="emission" color="1.0 1.0 1.0" strength="1.0" />
    <connect from="emission emission" to="output surface" />
  </shader>
  <state shader="light/Area.ellipse">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 0.2674988806247711 -0.9635581970214844 0.0 0.0 0.9635581970214844 0.2674988806247711 0.0 0.5 2.5 1.2000000476837158 1.0">
  <light light_type="area" sizeu="1.5" sizev="0.6000000238418579" ellipse="true" spread="3.1415927410125732" strength="48.00000190734863 64.00000095367432 80.0" cast_shadow="true" use_mis="true" use_caustics="false" max_bounces="1024" is_portal="false" />
  </transform>
  </state>
  <background visibility="31" transparent="false" transparent_glass="false" transparent_roughness_threshold="0.0" use_shader="true">
    <background_shader name="Background" color="0.019999999552965164 0.019999999552965164 0.02500000037252903" strength="1.0" />
    <connect from="Background background" to="output surface" />
  </background>
  <state shader="default_background">
    <transform matrix="1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0">
  <light light_type="background" map_resolution="0" use_mis="true" max_bounces="1024" use_caustics="false" />
  </transform>
  </state>
</cycles>
