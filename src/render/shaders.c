/* GLSL sources. Light kinds: 0 directional, 1 point, 2 spot (LightKind).
 * Fog kinds: 0 none, 1 linear, 2 exponential (FogKind). */
#include "shaders.h"

#include <stdio.h>

#define STR2(x) #x
#define STR(x) STR2(x)

/* The shape shaders are compiled in variants (shader_variant_defines):
 * llvmpipe runs both sides of every branch, so code a shape does not need
 * (texture sampling, fog, lighting for unlit shapes) is left out at
 * compile time rather than skipped at run time. */
const char shape_vertex_shader[] =
    /* a layer's colour pass finds its depth pass's fragments by EQUAL */
    "invariant gl_Position;\n"
    "layout(location = 0) in vec3 a_position;\n"
    "layout(location = 1) in vec3 a_normal;\n"
    "layout(location = 2) in vec3 a_color;\n"
    "layout(location = 3) in vec2 a_texcoord;\n"
    "uniform mat4 u_view_projection;\n"
    "out vec3 v_world;\n"
    "#if LIT\n"
    "out vec3 v_normal;\n"
    "#endif\n"
    "#if VERTEX_COLOR\n"
    "out vec3 v_color;\n"
    "#endif\n"
    "#if TEXTURED\n"
    "out vec2 v_texcoord;\n"
    "#endif\n"
    "#if BATCHED\n"
    /* world-space vertices carrying their Material (batch.h) */
    "layout(location = 4) in vec3 a_diffuse;\n"
    "layout(location = 5) in vec3 a_specular;\n"
    "layout(location = 6) in vec3 a_emissive;\n"
    "layout(location = 7) in vec3 a_params;\n" /* ambientIntensity, shininess, transparency */
    "flat out vec3 v_diffuse, v_specular, v_emissive;\n"
    "flat out vec3 v_params;\n"
    "#else\n"
    "uniform mat4 u_model;\n"
    "uniform mat3 u_normal_matrix;\n"
    "#endif\n"
    "void main() {\n"
    "#if BATCHED\n"
    "  vec4 world = vec4(a_position, 1.0);\n"
    "  v_diffuse = a_diffuse;\n"
    "  v_specular = a_specular;\n"
    "  v_emissive = a_emissive;\n"
    "  v_params = a_params;\n"
    "#else\n"
    "  vec4 world = u_model * vec4(a_position, 1.0);\n"
    "#endif\n"
    "  v_world = world.xyz;\n"
    "#if LIT\n"
    "#if BATCHED\n"
    "  v_normal = a_normal;\n"
    "#else\n"
    "  v_normal = u_normal_matrix * a_normal;\n"
    "#endif\n"
    "#endif\n"
    "#if VERTEX_COLOR\n"
    "  v_color = a_color;\n"
    "#endif\n"
    "#if TEXTURED\n"
    "  v_texcoord = a_texcoord;\n"
    "#endif\n"
    "  gl_Position = u_view_projection * world;\n"
    "}\n";

/* The lighting equations of 4.14, shared by the forward shader and the
 * deferred light pass. The lights arrive sorted by kind: directional ones
 * in [0, DIRECTIONAL_END), point lights up to POINT_END, spot lights up
 * to LIGHT_END, so no loop branches on the kind; the bounds are the
 * variant's constants, since llvmpipe pays dearly for loops whose bound
 * it does not know. */
const char lighting_functions[] =
    "#define MAX_LIGHTS " STR(SHADER_MAX_LIGHTS) "\n"
    "uniform vec3 u_eye;\n"
    "uniform vec3 u_light_color[MAX_LIGHTS], u_light_location[MAX_LIGHTS];\n"
    "uniform vec3 u_light_direction[MAX_LIGHTS], u_light_attenuation[MAX_LIGHTS];\n"
    "uniform vec3 u_light_local_location[MAX_LIGHTS];\n"
    "uniform float u_light_intensity[MAX_LIGHTS], u_light_ambient[MAX_LIGHTS];\n"
    "uniform float u_light_radius[MAX_LIGHTS], u_light_beam[MAX_LIGHTS], u_light_cutoff[MAX_LIGHTS];\n"
    "uniform mat4 u_light_to_local[MAX_LIGHTS];\n"
    "float cdot(vec3 a, vec3 b) { return max(dot(a, b), 0.0); }\n"
    /* Table 4.7 */
    "float spot_factor(float a, float bw, float co) {\n"
    "  if (a >= co) return 0.0;\n"
    "  if (a <= bw) return 1.0;\n"
    "  return (a - co) / (bw - co);\n"
    "}\n"
    /* 1 / max(c1 + c2 dL + c3 dL^2, 1), dL in the light's coordinate
     * system; 0 beyond the radius */
    "float attenuation(int i, vec3 world) {\n"
    "  vec3 lp = (u_light_to_local[i] * vec4(world, 1.0)).xyz;\n"
    "  float dl = length(lp - u_light_local_location[i]);\n"
    "  vec3 c = u_light_attenuation[i];\n"
    "  return dl > u_light_radius[i] ? 0.0 : 1.0 / max(c.x + c.y * dl + c.z * dl * dl, 1.0);\n"
    "}\n"
    /* one light's ambient + diffuse + specular, before attenuation and spot */
    "vec3 light_terms(int i, vec3 L, vec3 N, vec3 V, vec3 od, vec3 ms, float ma, float shin) {\n"
    "  vec3 H = normalize(L + V);\n"
    /* pow(0, 0) is undefined in GLSL (NaN in llvmpipe); the lighting
     * model's x^0 is 1 */
    "  float spec = shin > 0.0 ? pow(cdot(N, H), shin * 128.0) : 1.0;\n"
    "  vec3 ambient = u_light_ambient[i] * od * ma;\n"
    "  vec3 diffuse = u_light_intensity[i] * od * cdot(N, L);\n"
    "  vec3 specular = u_light_intensity[i] * ms * spec;\n"
    "  return u_light_color[i] * (ambient + diffuse + specular);\n"
    "}\n"
    /* the lit colour, before fog; N is the unit normal facing the viewer's
     * side for two-sided shapes */
    "vec3 lit_colour(vec3 world, vec3 N, vec3 od, vec3 ms, vec3 me, float ma, float shin) {\n"
    "  vec3 V = normalize(u_eye - world);\n"
    "  vec3 sum = vec3(0.0);\n"
    "  for (int i = 0; i < DIRECTIONAL_END; i++)\n"
    "    sum += light_terms(i, normalize(-u_light_direction[i]), N, V, od, ms, ma, shin);\n"
    /* a light of weight 0 (beyond its radius, outside the cone) adds
     * nothing, even where its terms are not numbers (L = -V) */
    "  for (int i = DIRECTIONAL_END; i < POINT_END; i++) {\n"
    "    float att = attenuation(i, world);\n"
    "    vec3 L = normalize(u_light_location[i] - world);\n"
    "    vec3 t = att * light_terms(i, L, N, V, od, ms, ma, shin);\n"
    "    sum += att > 0.0 ? t : vec3(0.0);\n"
    "  }\n"
    "  for (int i = POINT_END; i < LIGHT_END; i++) {\n"
    "    float att = attenuation(i, world);\n"
    "    vec3 L = normalize(u_light_location[i] - world);\n"
    "    float ca = clamp(-dot(L, normalize(u_light_direction[i])), -1.0, 1.0);\n"
    "    float w = att * spot_factor(acos(ca), u_light_beam[i], u_light_cutoff[i]);\n"
    "    vec3 t = w * light_terms(i, L, N, V, od, ms, ma, shin);\n"
    "    sum += w > 0.0 ? t : vec3(0.0);\n"
    "  }\n"
    "  return me + sum;\n"
    "}\n"
    "#if FOG_KIND\n"
    "uniform vec3 u_fog_color;\n"
    "uniform float u_fog_range;\n"
    "uniform mat4 u_fog_to_local;\n"
    "#endif\n"
    /* Table 4.8, dV in the fog's coordinate system */
    "vec3 fogged(vec3 world, vec3 colour) {\n"
    "#if FOG_KIND\n"
    "  vec3 fp = (u_fog_to_local * vec4(world, 1.0)).xyz;\n"
    "  vec3 fe = (u_fog_to_local * vec4(u_eye, 1.0)).xyz;\n"
    "  float dv = length(fp - fe), f0 = 1.0;\n"
    "  if (dv >= u_fog_range) f0 = 0.0;\n"
    "#if FOG_KIND == 1\n"
    "  else f0 = (u_fog_range - dv) / u_fog_range;\n"
    "#else\n"
    "  else f0 = exp(-dv / (u_fog_range - dv));\n"
    "#endif\n"
    "  colour = u_fog_color * (1.0 - f0) + f0 * colour;\n"
    "#endif\n"
    "  return colour;\n"
    "}\n";

/* GBUFFER: instead of the colour, the inputs of the lighting equations
 * for the deferred light pass (framebuffers.h). */
const char shape_fragment_shader[] =
    "in vec3 v_world;\n"
    "#if PEEL_DEPTH\n"
    "layout(location = 1) out float peel_z;\n"
    "#elif GBUFFER\n"
    /* location 0 is the colour (framebuffers.h) */
    "layout(location = 1) out vec4 g_position;\n" /* world xyz, shininess */
    "layout(location = 2) out vec4 g_normal;\n"   /* facing the viewer's side, ambientIntensity */
    "layout(location = 3) out vec4 g_diffuse;\n"  /* od of Tables 4.5/4.6 */
    "layout(location = 4) out vec4 g_specular;\n"
    "layout(location = 5) out vec4 g_emissive;\n"
    "#else\n"
    "layout(location = 0) out vec4 frag;\n"
    "#endif\n"
    "#if VERTEX_COLOR\n"
    "in vec3 v_color;\n"
    "#endif\n"
    "#if TEXTURED\n"
    "in vec2 v_texcoord;\n"
    "uniform int u_tex_components;\n"
    "uniform sampler2D u_texture;\n"
    "uniform mat3 u_texture_matrix3;\n"
    "#endif\n"
    "#if BATCHED\n"
    "flat in vec3 v_diffuse, v_specular, v_emissive;\n"
    "flat in vec3 v_params;\n"
    "#else\n"
    /* u_diffuse of an unlit shape: its colour without Color or texture */
    "uniform vec3 u_diffuse, u_specular, u_emissive;\n"
    "uniform float u_ambient_intensity, u_shininess, u_transparency;\n"
    "#endif\n"
    "#if LIT\n"
    "in vec3 v_normal;\n"
    "uniform bool u_two_sided;\n"
    "#endif\n"
    /* peel.h: not behind the opaque surfaces; in a layer's depth pass,
     * only what lies behind the previous layer */
    "#if PEEL || PEEL_DEPTH\n"
    "uniform sampler2D u_opaque_z;\n"
    "#endif\n"
    "#if PEEL_DEPTH\n"
    "uniform bool u_peel_test;\n"
    "uniform sampler2D u_peel_z;\n"
    "#endif\n"
    "void main() {\n"
    "#if PEEL || PEEL_DEPTH\n"
    "  ivec2 at = ivec2(gl_FragCoord.xy);\n"
    "  if (gl_FragCoord.z > texelFetch(u_opaque_z, at, 0).r) discard;\n"
    "#endif\n"
    "#if PEEL_DEPTH\n"
    "  if (u_peel_test && gl_FragCoord.z <= texelFetch(u_peel_z, at, 0).r) discard;\n"
    "#endif\n"
    /* the Material: the vertex's for a batch, else uniforms */
    "#if BATCHED\n"
    "  vec3 m_diffuse = v_diffuse, m_specular = v_specular, m_emissive = v_emissive;\n"
    "  float m_ambient = v_params.x, m_shininess = v_params.y, m_transparency = v_params.z;\n"
    "#else\n"
    "  vec3 m_diffuse = u_diffuse, m_specular = u_specular, m_emissive = u_emissive;\n"
    "  float m_ambient = u_ambient_intensity, m_shininess = u_shininess, m_transparency = u_transparency;\n"
    "#endif\n"
    /* Tables 4.5 and 4.6: the base colour and alpha */
    "#if VERTEX_COLOR\n"
    "  vec3 od = v_color;\n"
    "#else\n"
    "  vec3 od = m_diffuse;\n"
    "#endif\n"
    "  float alpha = 1.0 - m_transparency;\n"
    "#if TEXTURED\n"
    "  vec2 st = (u_texture_matrix3 * vec3(v_texcoord, 1.0)).xy;\n"
    "  vec4 t = texture(u_texture, st);\n"
    "  if (u_tex_components <= 2) od = t.r * od; else od = t.rgb;\n"
    "  if (u_tex_components == 2 || u_tex_components == 4) alpha = t.a;\n"
    "#endif\n"
    "#if PEEL_DEPTH\n"
    /* alpha 0 changes nothing: no layer for it */
    "  if (alpha <= 0.0) discard;\n"
    "  peel_z = gl_FragCoord.z;\n"
    "#else\n"
    "#if LIT\n"
    "  vec3 n = u_two_sided && !gl_FrontFacing ? -v_normal : v_normal;\n"
    "#endif\n"
    "#if GBUFFER\n"
    "  g_position = vec4(v_world, m_shininess);\n"
    "  g_normal = vec4(n, m_ambient);\n"
    "  g_diffuse = vec4(od, 1.0);\n"
    "  g_specular = vec4(m_specular, 1.0);\n"
    "  g_emissive = vec4(m_emissive, 1.0);\n"
    "#else\n"
    "#if LIT\n"
    "  vec3 colour = lit_colour(v_world, normalize(n), od, m_specular, m_emissive, m_ambient, m_shininess);\n"
    "#else\n"
    "  vec3 colour = od;\n"
    "#endif\n"
    "  frag = vec4(clamp(fogged(v_world, colour), 0.0, 1.0), clamp(alpha, 0.0, 1.0));\n"
    "#endif\n"
    "#endif\n"
    "}\n";

/* A triangle over the whole viewport. */
const char full_screen_vertex_shader[] =
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;\n"
    "  gl_Position = vec4(p, 0.0, 1.0);\n"
    "}\n";

/* The deferred light pass: the pixels read the G-buffer the GBUFFER
 * variant wrote and are lit as the forward shader would have lit them
 * (the stencil keeps it to the pixels of one set of lights). */
const char deferred_fragment_shader[] =
    "uniform sampler2D u_g_position, u_g_normal, u_g_diffuse, u_g_specular, u_g_emissive;\n"
    "out vec4 frag;\n"
    "void main() {\n"
    "  ivec2 at = ivec2(gl_FragCoord.xy);\n"
    "  vec4 p = texelFetch(u_g_position, at, 0), n = texelFetch(u_g_normal, at, 0);\n"
    "  vec3 od = texelFetch(u_g_diffuse, at, 0).rgb;\n"
    "  vec3 ms = texelFetch(u_g_specular, at, 0).rgb, me = texelFetch(u_g_emissive, at, 0).rgb;\n"
    "  vec3 colour = lit_colour(p.xyz, normalize(n.xyz), od, ms, me, n.w, p.w);\n"
    "  frag = vec4(clamp(fogged(p.xyz, colour), 0.0, 1.0), 1.0);\n"
    "}\n";

/* Depth peeling (peel.h): a layer premultiplied, for blending under the
 * layers before it; then the layers over the colour under them. */
const char peel_composite_fragment_shader[] =
    "uniform sampler2D u_a;\n"
    "out vec4 frag;\n"
    "void main() {\n"
    "  vec4 c = texelFetch(u_a, ivec2(gl_FragCoord.xy), 0);\n"
    "  frag = vec4(c.rgb * c.a, c.a);\n"
    "}\n";

const char peel_resolve_fragment_shader[] =
    "uniform sampler2D u_a, u_b;\n" /* the layers, the colour under them */
    "out vec4 frag;\n"
    "void main() {\n"
    "  ivec2 at = ivec2(gl_FragCoord.xy);\n"
    "  vec4 layers = texelFetch(u_a, at, 0);\n"
    "  frag = vec4(layers.rgb + layers.a * texelFetch(u_b, at, 0).rgb, 1.0);\n"
    "}\n";

/* A full-screen triangle; the direction of each pixel, in the
 * Background's coordinate system, picks the sky or ground colour. */
const char background_vertex_shader[] =
    "uniform mat4 u_inverse_rotation;\n" /* clip -> background directions */
    "out vec3 v_dir;\n"
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;\n"
    "  vec4 d = u_inverse_rotation * vec4(p, 1.0, 1.0);\n"
    "  v_dir = d.xyz / d.w;\n"
    "  gl_Position = vec4(p, 0.999999, 1.0);\n"
    "}\n";

/* 6.5: skyColor[k] at skyAngle[k-1] from the zenith, groundColor[k] at
 * groundAngle[k-1] from the nadir, linearly between; the ground covers
 * the sky where it is given. */
const char background_fragment_shader[] =
    "#define MAX_COLORS 16\n"
    "in vec3 v_dir;\n"
    "out vec4 frag;\n"
    "uniform int u_sky_count, u_ground_count;\n"
    "uniform vec3 u_sky[MAX_COLORS], u_ground[MAX_COLORS];\n"
    "uniform float u_sky_angle[MAX_COLORS], u_ground_angle[MAX_COLORS];\n"
    "vec3 ramp(float a, int n, vec3 colors[MAX_COLORS], float angles[MAX_COLORS]) {\n"
    "  if (n == 1 || a <= 0.0) return colors[0];\n"
    "  float prev = 0.0;\n"
    "  for (int k = 1; k < n; k++) {\n"
    "    float next = angles[k - 1];\n"
    "    if (a <= next) return mix(colors[k - 1], colors[k], next > prev ? (a - prev) / (next - prev) : 1.0);\n"
    "    prev = next;\n"
    "  }\n"
    "  return colors[n - 1];\n"
    "}\n"
    /* 6.5: the panorama's cube, faces in BackgroundFace order (back,
     * bottom, front, left, right, top); each image the right way up seen
     * from the centre: the side faces with +Y up, the top with +Z up,
     * the bottom with -Z up. Sampled at its full size (no mipmaps: the
     * face is chosen per pixel). */
    "uniform int u_faces;\n"
    "uniform sampler2D u_back, u_bottom, u_front, u_left, u_right, u_top;\n"
    "vec4 panorama(vec3 d) {\n"
    "  vec3 a = abs(d);\n"
    "  int face; vec2 st;\n"
    "  if (a.z >= a.x && a.z >= a.y) {\n"
    "    face = d.z < 0.0 ? 2 : 0;\n"
    "    st = vec2(d.z < 0.0 ? d.x : -d.x, d.y) / a.z;\n"
    "  } else if (a.x >= a.y) {\n"
    "    face = d.x < 0.0 ? 3 : 4;\n"
    "    st = vec2(d.x < 0.0 ? -d.z : d.z, d.y) / a.x;\n"
    "  } else {\n"
    "    face = d.y > 0.0 ? 5 : 1;\n"
    "    st = vec2(d.x, d.y > 0.0 ? d.z : -d.z) / a.y;\n"
    "  }\n"
    "  if ((u_faces & (1 << face)) == 0) return vec4(0.0);\n"
    "  st = st * 0.5 + 0.5;\n"
    "  if (face == 0) return textureLod(u_back, st, 0.0);\n"
    "  if (face == 1) return textureLod(u_bottom, st, 0.0);\n"
    "  if (face == 2) return textureLod(u_front, st, 0.0);\n"
    "  if (face == 3) return textureLod(u_left, st, 0.0);\n"
    "  if (face == 4) return textureLod(u_right, st, 0.0);\n"
    "  return textureLod(u_top, st, 0.0);\n"
    "}\n"
    "void main() {\n"
    "  vec3 d = normalize(v_dir);\n"
    "  float from_zenith = acos(clamp(d.y, -1.0, 1.0));\n"
    "  float from_nadir = 3.14159265358979 - from_zenith;\n"
    "  vec3 c = u_sky_count > 0 ? ramp(from_zenith, u_sky_count, u_sky, u_sky_angle) : vec3(0.0);\n"
    "  if (u_ground_count > 1 && from_nadir <= u_ground_angle[u_ground_count - 2])\n"
    "    c = ramp(from_nadir, u_ground_count, u_ground, u_ground_angle);\n"
    "  if (u_faces != 0) {\n"
    "    vec4 p = panorama(d);\n"
    "    c = mix(c, p.rgb, p.a); /* its transparency shows the sky */\n"
    "  }\n"
    "  frag = vec4(c, 1.0);\n"
    "}\n";

void shader_variant_defines(unsigned key, const int lights[3], char *buf, size_t n)
{
    snprintf(buf, n,
             "#define LIT %d\n#define BATCHED %d\n#define VERTEX_COLOR %d\n#define TEXTURED %d\n"
             "#define GBUFFER %d\n#define PEEL %d\n#define PEEL_DEPTH %d\n#define FOG_KIND %u\n"
             "#define DIRECTIONAL_END %d\n#define POINT_END %d\n#define LIGHT_END %d\n",
             (key & SHADER_LIT) != 0, (key & SHADER_BATCHED) != 0, (key & SHADER_VERTEX_COLOR) != 0,
             (key & SHADER_TEXTURED) != 0, (key & SHADER_GBUFFER) != 0, (key & SHADER_PEEL) != 0,
             (key & SHADER_PEEL_DEPTH) != 0,
             key >> SHADER_FOG_SHIFT, lights[0],
             lights[0] + lights[1], lights[0] + lights[1] + lights[2]);
}
