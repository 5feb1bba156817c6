// Lab 10: what the kit gives your refract.glsl (the lab's shaders include
// this file before yours): the crossing record, the Fresnel modes, the
// surroundings as seen from the glass (environment()), and the back surface
// found in the back faces' depth and normals (back_surface()).

const int FRESNEL_EXACT = 0, FRESNEL_SCHLICK = 1, FRESNEL_OFF = 2;

// What happens where a ray meets the glass (cross_surface() fills it):
// as crossing_t in student.h.
struct crossing {
    vec3 reflected;      // the mirror direction (unit)
    vec3 refracted;      // the refracted direction (unit); zero at total internal reflection
    float reflectance;   // R
    float transmittance; // T = 1 - R
    bool entering;       // from the air into the glass
    bool tir;            // total internal reflection
};

uniform samplerCube u_env; // the surroundings seen from the glass: environment, ground and chart (radiance)

// The radiance arriving from direction d (any length but zero), from the
// cube's finest level, as the ray-traced reference sees it: the hardware's
// choice of level would blur the rim, where neighbouring pixels' rays
// diverge, and on a software rasteriser a second kind of look-up would
// cost as much as the first.
vec3 environment(vec3 d) {
    return textureLod(u_env, d, 0.0).rgb;
}

uniform sampler2D u_back_normal; // the glass's nearest back faces: outward normal (xyz), 1 where they are (w)
uniform sampler2D u_back_depth;  // and their window depth (0 near .. 1 far; 1 where there is no glass)
uniform mat4 u_view_proj;
uniform float u_reach; // no straight path inside the glass is longer (its bounding box's diagonal)

// The pixel of clip-space point q and the gap between the glass's back
// surface and q along it: above 0 while q is in front of the back surface
// (inside), below 0 past it, and -1 where no back face covers the pixel.
float glass_back_gap(vec4 q, out ivec2 px) {
    vec3 ndc = q.xyz / q.w;
    vec2 size = vec2(textureSize(u_back_depth, 0));
    vec2 xy = (ndc.xy * 0.5 + 0.5) * size;
    px = ivec2(floor(xy));
    if (q.w <= 0.0 || any(lessThan(xy, vec2(0.0))) || any(greaterThanEqual(xy, size))) return -1.0;
    float back = texelFetch(u_back_depth, px, 0).r;
    return back < 1.0 ? back - (ndc.z * 0.5 + 0.5) : -1.0;
}

// Where the ray from p (on the glass's front surface) along t (into the
// glass) meets the back surface, by marching along it in image space until
// it passes the back faces' depth, then halving the last step: the exit
// point and the back surface's outward normal there. False when the ray
// never passes the back faces, or its last pixel inside has none (it
// leaves the picture, or the glass has no back here): exit_point and
// exit_normal then mean nothing. The march runs in clip space, where the
// ray's image is a straight line too.
bool back_surface(vec3 p, vec3 t, out vec3 exit_point, out vec3 exit_normal) {
    const int STEPS = 16, HALVINGS = 8;
    vec4 from = u_view_proj * vec4(p, 1.0), span = u_view_proj * vec4(u_reach * t, 0.0);
    float lo = 0.0, hi = -1.0;
    ivec2 px;
    for (int k = 1; k <= STEPS; k++) {
        float s = float(k) / float(STEPS);
        if (glass_back_gap(from + s * span, px) <= 0.0) {
            hi = s;
            break;
        }
        lo = s;
    }
    exit_point = p + u_reach * t;
    exit_normal = t;
    if (hi < 0.0) return false;
    for (int k = 0; k < HALVINGS; k++) {
        float m = 0.5 * (lo + hi);
        if (glass_back_gap(from + m * span, px) > 0.0) lo = m;
        else hi = m;
    }
    exit_point = p + hi * u_reach * t;
    // The normal from the exit's pixel, or, where the ray left the glass's
    // outline, from the last pixel inside it.
    if (glass_back_gap(from + hi * span, px) == -1.0 && glass_back_gap(from + lo * span, px) == -1.0) return false;
    exit_normal = normalize(texelFetch(u_back_normal, px, 0).xyz);
    return true;
}
