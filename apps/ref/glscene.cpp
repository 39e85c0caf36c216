/*
 * glscene.cpp - a fp_scene's state and draw on real Mesa (glscene.h), the
 * code fastphong-ref renders its references with.
 */
#include "glscene.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace fpref {

namespace {

/* ---- GLSL Phong -------------------------------------------------------------- */

const char *const vertex_src =
    "#version 120\n"
    "varying vec3 v_normal;   /* eye space, unit per vertex (GL_NORMALIZE) */\n"
    "varying vec3 v_eye;      /* eye-space position, divided by w */\n"
    "void main()\n"
    "{\n"
    "    vec4 e = gl_ModelViewMatrix * gl_Vertex;\n"
    "    v_eye = e.xyz / e.w;\n"
    "    vec3 n = gl_NormalMatrix * gl_Normal;\n"
    "    float l2 = dot(n, n);\n"
    "    v_normal = l2 > 0.0 ? n * inversesqrt(l2) : n;\n"
    "    gl_Position = ftransform();\n"
    "}\n";

/* The GL 1.5 section 2.14.1 equation, per fragment:
 *   c = e_cm + a_cm a_cs + sum_i att_i spot_i [a_cm a_cli
 *       + (n.VP_i)+ d_cm d_cli + f_i (n.h_i)+^s_rm s_cm s_cli]
 * NLIGHTS and the two switches are compile-time constants so the loop
 * unrolls with constant indices into gl_LightSource[]. */
const char *const fragment_body =
    "varying vec3 v_normal;\n"
    "varying vec3 v_eye;\n"
    "void main()\n"
    "{\n"
    "    vec3 n = v_normal;\n"
    "    float l2 = dot(n, n);\n"
    "    if (l2 > 0.0) n *= inversesqrt(l2);\n"
    "    bool back = TWO_SIDE && !gl_FrontFacing;\n"
    "    if (back) n = -n;\n"
    "    vec4 m_em = back ? gl_BackMaterial.emission : gl_FrontMaterial.emission;\n"
    "    vec4 m_am = back ? gl_BackMaterial.ambient : gl_FrontMaterial.ambient;\n"
    "    vec4 m_di = back ? gl_BackMaterial.diffuse : gl_FrontMaterial.diffuse;\n"
    "    vec4 m_sp = back ? gl_BackMaterial.specular : gl_FrontMaterial.specular;\n"
    "    float m_sh = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;\n"
    "    vec3 c = m_em.rgb + m_am.rgb * gl_LightModel.ambient.rgb;\n"
    "    vec3 v = LOCAL_VIEWER ? normalize(-v_eye) : vec3(0.0, 0.0, 1.0);\n"
    "    for (int i = 0; i < NLIGHTS; i++) {\n"
    "        vec3 L;\n"
    "        float att = 1.0;\n"
    "        if (gl_LightSource[i].position.w != 0.0) {\n"
    "            vec3 d = gl_LightSource[i].position.xyz / gl_LightSource[i].position.w - v_eye;\n"
    "            float dist = length(d);\n"
    "            L = dist > 0.0 ? d / dist : d;\n"
    "            float den = gl_LightSource[i].constantAttenuation\n"
    "                      + gl_LightSource[i].linearAttenuation * dist\n"
    "                      + gl_LightSource[i].quadraticAttenuation * dist * dist;\n"
    "            att = den > 0.0 ? 1.0 / den : 0.0;\n"
    "        } else {\n"
    "            L = normalize(gl_LightSource[i].position.xyz);\n"
    "        }\n"
    "        if (gl_LightSource[i].spotCutoff != 180.0) {\n"
    "            float s = dot(-L, normalize(gl_LightSource[i].spotDirection));\n"
    "            if (s >= gl_LightSource[i].spotCosCutoff)\n"
    "                att *= gl_LightSource[i].spotExponent == 0.0 ? 1.0\n"
    "                       : pow(max(s, 0.0), gl_LightSource[i].spotExponent);\n"
    "            else\n"
    "                att = 0.0;\n"
    "        }\n"
    "        vec3 ca = m_am.rgb * gl_LightSource[i].ambient.rgb;\n"
    "        float nl = dot(n, L);\n"
    "        if (nl > 0.0) {\n"
    "            ca += nl * m_di.rgb * gl_LightSource[i].diffuse.rgb;\n"
    "            float nh = dot(n, normalize(L + v));\n"
    "            if (nh > 0.0) {\n"
    "                float sp = m_sh == 0.0 ? 1.0 : pow(nh, m_sh);\n"
    "                ca += sp * m_sp.rgb * gl_LightSource[i].specular.rgb;\n"
    "            }\n"
    "        }\n"
    "        c += att * ca;\n"
    "    }\n"
    "    gl_FragColor = vec4(clamp(c, 0.0, 1.0), clamp(m_di.a, 0.0, 1.0));\n"
    "}\n";

GLuint compile(GLenum type, const std::string &src)
{
    GLuint sh = G.glCreateShader(type);
    const char *p = src.c_str();
    G.glShaderSource(sh, 1, &p, nullptr);
    G.glCompileShader(sh);
    GLint ok = 0;
    G.glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        G.glGetShaderInfoLog(sh, sizeof log, nullptr, log);
        std::fprintf(stderr, "GLSL Phong: shader compile failed:\n%s\n", log);
        G.glDeleteShader(sh);
        return 0;
    }
    return sh;
}

} // namespace

GLuint phong_program(const fp_scene &s)
{
    char head[256];
    std::snprintf(head, sizeof head,
                  "#version 120\n#define NLIGHTS %d\n#define LOCAL_VIEWER %s\n"
                  "#define TWO_SIDE %s\n",
                  s.nlights, s.local_viewer ? "true" : "false",
                  s.two_side ? "true" : "false");
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_src);
    GLuint fs = compile(GL_FRAGMENT_SHADER, std::string(head) + fragment_body);
    if (!vs || !fs)
        return 0;
    GLuint prog = G.glCreateProgram();
    G.glAttachShader(prog, vs);
    G.glAttachShader(prog, fs);
    G.glLinkProgram(prog);
    G.glDeleteShader(vs);
    G.glDeleteShader(fs);
    GLint ok = 0;
    G.glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        G.glGetProgramInfoLog(prog, sizeof log, nullptr, log);
        std::fprintf(stderr, "GLSL Phong: program link failed:\n%s\n", log);
        G.glDeleteProgram(prog);
        return 0;
    }
    return prog;
}

/* ---- scene state ------------------------------------------------------------- */

/* fp_perspective(): h = n tan(fovy/2), fp_frustum(-h a, h a, -h, h, n, f),
 * each entry computed in double and rounded to float. */
void projection_matrix(const fp_scene_camera &c, double aspect, float m[16])
{
    double n = c.znear, f = c.zfar;
    double h = n * std::tan(c.fovy_deg * 3.14159265358979323846 / 360.0);
    double l = -h * aspect, r = h * aspect, b = -h, t = h;
    for (int i = 0; i < 16; i++)
        m[i] = 0.0f;
    m[0] = static_cast<float>(2 * n / (r - l));
    m[5] = static_cast<float>(2 * n / (t - b));
    m[8] = static_cast<float>((r + l) / (r - l));
    m[9] = static_cast<float>((t + b) / (t - b));
    m[10] = static_cast<float>(-(f + n) / (f - n));
    m[11] = -1.0f;
    m[14] = static_cast<float>(-2 * f * n / (f - n));
}

void apply_scene(const fp_scene &s, int w, int h, fp_enum shading)
{
    float proj[16], view[16];
    G.glViewport(0, 0, w, h);
    G.glDepthRange(0.0, 1.0);
    projection_matrix(s.camera, static_cast<double>(w) / h, proj);
    G.glMatrixMode(GL_PROJECTION);
    G.glLoadMatrixf(proj);
    G.glMatrixMode(GL_MODELVIEW);
    fp_scene_view_matrix(&s.camera, view);
    G.glLoadMatrixf(view);

    for (int i = 0; i < FP_SCENE_MAX_LIGHTS; i++) {
        GLenum id = GL_LIGHT0 + i;
        const fp_scene_light &l = s.lights[i];
        if (i >= s.nlights) {
            G.glDisable(id);
            continue;
        }
        G.glEnable(id);
        G.glLightfv(id, GL_AMBIENT, l.ambient);
        G.glLightfv(id, GL_DIFFUSE, l.diffuse);
        G.glLightfv(id, GL_SPECULAR, l.specular);
        G.glLightfv(id, GL_POSITION, l.position);
        G.glLightfv(id, GL_SPOT_DIRECTION, l.spot_direction);
        G.glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        G.glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        G.glLightf(id, GL_CONSTANT_ATTENUATION, l.attenuation[0]);
        G.glLightf(id, GL_LINEAR_ATTENUATION, l.attenuation[1]);
        G.glLightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation[2]);
    }
    G.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s.global_ambient);
    G.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.local_viewer ? 1 : 0);
    G.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.two_side ? 1 : 0);
    G.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

    G.glDisable(GL_COLOR_MATERIAL);
    const fp_scene_material &m = s.material;
    G.glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient);
    G.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse);
    G.glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular);
    G.glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emission);
    G.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);

    G.glEnable(GL_LIGHTING);
    G.glEnable(GL_NORMALIZE);
    G.glEnable(GL_DEPTH_TEST);
    G.glDepthFunc(GL_LESS);
    G.glDepthMask(GL_TRUE);
    if (s.no_cull)
        G.glDisable(GL_CULL_FACE);
    else
        G.glEnable(GL_CULL_FACE);
    G.glCullFace(GL_BACK);
    G.glFrontFace(GL_CCW);
    G.glDisable(GL_DITHER);
    G.glShadeModel(shading == FP_FLAT ? GL_FLAT : GL_SMOOTH);

    G.glClearColor(s.clear_color[0], s.clear_color[1], s.clear_color[2],
                   s.clear_color[3]);
    G.glClearDepth(1.0);

    G.glEnableClientState(GL_VERTEX_ARRAY);
    G.glEnableClientState(GL_NORMAL_ARRAY);
    G.glVertexPointer(3, GL_FLOAT, 0, s.positions);
    G.glNormalPointer(GL_FLOAT, 0, s.normals);
}

/* ---- ID pass ----------------------------------------------------------------- */

bool draw_id_pass(const fp_scene &s, int w, int h, std::vector<uint32_t> *ids)
{
    apply_scene(s, w, h, FP_FLAT);
    G.glUseProgram(0);
    G.glDisable(GL_LIGHTING);
    G.glDisable(GL_DITHER);
    G.glShadeModel(GL_FLAT);
    G.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    G.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    G.glBegin(GL_TRIANGLES);
    for (int t = 0; t < s.ntriangles; t++) {
        float c[3];
        id_colour(static_cast<uint32_t>(t), c);
        G.glColor4f(c[0], c[1], c[2], 1.0f);
        for (int k = 0; k < 3; k++) {
            const float *p = s.positions + 3 * static_cast<size_t>(s.indices[3 * t + k]);
            G.glVertex3f(p[0], p[1], p[2]);
        }
    }
    G.glEnd();
    G.glFinish();
    std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4);
    G.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    G.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    ids->resize(static_cast<size_t>(w) * h);
    for (size_t i = 0; i < ids->size(); i++)
        (*ids)[i] = id_decode(&px[4 * i]);
    GLenum e = G.glGetError();
    while (G.glGetError() != GL_NO_ERROR) {
    }
    if (e != GL_NO_ERROR) {
        std::fprintf(stderr, "ID pass: GL error 0x%04x\n", e);
        return false;
    }
    return true;
}

} // namespace fpref
