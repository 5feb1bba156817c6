// Debevec's angular map (env.h's conventions; framework code, given to
// every lab and to lab 08's students as a worked example): the distance from
// the centre is linear in the angle from +z. (u, v) are image coordinates.
const float ENV_PI = 3.14159265358979;

vec2 env_dir_to_angular(vec3 d) {
    d = dot(d, d) > 0.0 ? normalize(d) : vec3(0.0, 0.0, 1.0);
    float rho = length(d.xy);
    if (rho < 1e-7) return vec2(d.z > 0.0 ? 0.5 : 1.0, 0.5);
    float r = acos(clamp(d.z, -1.0, 1.0)) / (ENV_PI * rho);
    return vec2(0.5 + 0.5 * d.x * r, 0.5 - 0.5 * d.y * r);
}

vec3 env_angular_to_dir(vec2 uv) {
    vec2 p = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
    float r = length(p);
    if (r > 1.0) return vec3(0.0);
    if (r < 1e-7) return vec3(0.0, 0.0, 1.0);
    float theta = ENV_PI * r;
    return vec3(p * (sin(theta) / r), cos(theta));
}
