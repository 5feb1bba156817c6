// The real spherical-harmonic basis to band 4, as sh_basis() in sh.c
// (shadelab/sh.h: index l*l + l + m, R&H's signs), and a function's value
// from its coefficients.
void sh_basis25(vec3 d, out float y[25]) {
    float x = d.x, yy = d.y, z = d.z, x2 = x * x, y2 = yy * yy, z2 = z * z;
    y[0] = 0.282094792;
    y[1] = 0.488602512 * yy, y[2] = 0.488602512 * z, y[3] = 0.488602512 * x;
    y[4] = 1.092548431 * x * yy, y[5] = 1.092548431 * yy * z, y[6] = 0.315391565 * (3.0 * z2 - 1.0);
    y[7] = 1.092548431 * x * z, y[8] = 0.546274215 * (x2 - y2);
    y[9] = 0.590043589 * yy * (3.0 * x2 - y2), y[10] = 2.890611442 * x * yy * z;
    y[11] = 0.457045799 * yy * (5.0 * z2 - 1.0), y[12] = 0.373176333 * z * (5.0 * z2 - 3.0);
    y[13] = 0.457045799 * x * (5.0 * z2 - 1.0), y[14] = 1.445305721 * z * (x2 - y2);
    y[15] = 0.590043589 * x * (x2 - 3.0 * y2);
    y[16] = 2.503342942 * x * yy * (x2 - y2), y[17] = 1.770130769 * yy * z * (3.0 * x2 - y2);
    y[18] = 0.946174696 * x * yy * (7.0 * z2 - 1.0), y[19] = 0.669046544 * yy * z * (7.0 * z2 - 3.0);
    y[20] = 0.105785547 * (35.0 * z2 * z2 - 30.0 * z2 + 3.0), y[21] = 0.669046544 * x * z * (7.0 * z2 - 3.0);
    y[22] = 0.473087348 * (x2 - y2) * (7.0 * z2 - 1.0), y[23] = 1.770130769 * x * z * (x2 - 3.0 * y2);
    y[24] = 0.625835735 * (x2 * (x2 - 3.0 * y2) - y2 * (3.0 * x2 - y2));
}

// The sum of c[k] Y_k(d) over the first `count` coefficients (<= 25).
vec3 sh_eval25(vec3 c[25], int count, vec3 d) {
    float y[25];
    sh_basis25(d, y);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < 25; k++)
        if (k < count) sum += c[k] * y[k];
    return sum;
}
