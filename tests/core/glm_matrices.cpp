// Builds matrices with glm itself, for the core's tests (the expectations' side).
// Each input line: a type ("f": glm::mat4, "d": glm::dmat4, "fd": built as glm::mat4 and
// converted with glm::dmat4(m)), then operations applied left to right as glm's
// M = op(M, ...) does (translate/rotate/scale post-multiply); a projection replaces M by
// M * P, and a rotation built another way (quat: glm::mat4_cast of glm::quat of Euler angles
// in degrees; eulerXYZ/eulerYXZ/eulerZYX: glm::eulerAngle*, degrees; lookAt: eye, centre, up)
// multiplies M by it.  Prints the 16 numbers in memory (column-major) order, %.9g for float, %.17g for double.
#define GLM_FORCE_CTOR_INIT
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

template <typename T>
static bool apply(glm::mat<4, 4, T> &m, const std::string &op, std::istream &in) {
    typedef glm::vec<3, T> V;
    T a[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    auto r = [&](int i) { return glm::radians(a[i]); };
    auto read = [&](int n) { for (int i = 0; i < n; ++i) in >> a[i]; return bool(in); };
    if (op == "translate" && read(3)) m = glm::translate(m, V(a[0], a[1], a[2]));
    else if (op == "rotate" && read(4)) m = glm::rotate(m, glm::radians(a[0]), V(a[1], a[2], a[3]));
    else if (op == "scale" && read(3)) m = glm::scale(m, V(a[0], a[1], a[2]));
    else if (op == "perspective" && read(4)) m = m * glm::perspective(glm::radians(a[0]), a[1], a[2], a[3]);
    else if (op == "perspectiveRH_ZO" && read(4)) m = m * glm::perspectiveRH_ZO(glm::radians(a[0]), a[1], a[2], a[3]);
    else if (op == "perspectiveLH_ZO" && read(4)) m = m * glm::perspectiveLH_ZO(glm::radians(a[0]), a[1], a[2], a[3]);
    else if (op == "perspectiveLH_NO" && read(4)) m = m * glm::perspectiveLH_NO(glm::radians(a[0]), a[1], a[2], a[3]);
    else if (op == "infinitePerspective" && read(3)) m = m * glm::infinitePerspective(glm::radians(a[0]), a[1], a[2]);
    else if (op == "frustum" && read(6)) m = m * glm::frustum(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (op == "frustumRH_ZO" && read(6)) m = m * glm::frustumRH_ZO(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (op == "frustumLH_ZO" && read(6)) m = m * glm::frustumLH_ZO(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (op == "ortho" && read(6)) m = m * glm::ortho(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (op == "orthoLH_ZO" && read(6)) m = m * glm::orthoLH_ZO(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (op == "quat" && read(3)) m = m * glm::mat4_cast(glm::qua<T>(V(r(0), r(1), r(2))));
    else if (op == "eulerXYZ" && read(3)) m = m * glm::eulerAngleXYZ(r(0), r(1), r(2));
    else if (op == "eulerYXZ" && read(3)) m = m * glm::eulerAngleYXZ(r(0), r(1), r(2));
    else if (op == "eulerZYX" && read(3)) m = m * glm::eulerAngleZYX(r(0), r(1), r(2));
    else if (op == "lookAt" && read(9))
        m = m * glm::lookAt(V(a[0], a[1], a[2]), V(a[3], a[4], a[5]), V(a[6], a[7], a[8]));
    else if (op == "flipy") m[1][1] *= T(-1);  // Vulkan: proj[1][1] *= -1
    else if (op == "set" && read(3)) m[int(a[0])][int(a[1])] = a[2];  // m[column][row] = value
    else return false;
    return true;
}

template <typename T>
static bool build(std::istream &in, glm::mat<4, 4, T> &m) {
    std::string op;
    while (in >> op)
        if (!apply(m, op, in)) return false;
    return true;
}

int main() {
    std::string line;
    while (std::getline(std::cin, line)) {
        std::istringstream in(line);
        std::string type;
        in >> type;
        bool ok;
        double out[16];
        if (type == "d") {
            glm::dmat4 m(1.0);
            ok = build(in, m);
            for (int i = 0; i < 16; ++i) out[i] = m[i / 4][i % 4];
        } else {
            glm::mat4 m(1.0f);
            ok = build(in, m);
            glm::dmat4 converted(m);
            for (int i = 0; i < 16; ++i) out[i] = converted[i / 4][i % 4];
        }
        if (!ok) { std::printf("error\n"); continue; }
        for (int i = 0; i < 16; ++i) std::printf(type == "d" || type == "fd" ? "%.17g%c" : "%.9g%c", out[i], i == 15 ? '\n' : ' ');
    }
    return 0;
}
