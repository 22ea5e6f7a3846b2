// A small scene, the way graphics code holds its transforms.  Build and look
// at it in a debugger with `bash scripts/demo.sh` (see the README).
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "d3dmatrix.h"

struct Camera {
    glm::mat4 view;
    glm::mat4 projection;  // OpenGL: right-handed, depth [-1, 1]
};

struct Node {
    const char *name;
    glm::mat4 local;
};

static D3DMATRIX d3d_perspective_fov_lh(float fovy, float aspect, float near_plane,
                                        float far_plane) {
    // D3DXMatrixPerspectiveFovLH: depth [0, 1], looking down +z
    float y_scale = 1.0f / std::tan(fovy / 2), x_scale = y_scale / aspect;
    D3DMATRIX out = {};
    out._11 = x_scale;
    out._22 = y_scale;
    out._33 = far_plane / (far_plane - near_plane);
    out._34 = 1.0f;
    out._43 = -near_plane * far_plane / (far_plane - near_plane);
    return out;
}

static D3DMATRIX d3d_translation(float x, float y, float z) {
    D3DMATRIX out = {};
    out._11 = out._22 = out._33 = out._44 = 1.0f;
    out._41 = x;  // row vectors: translation in the last row
    out._42 = y;
    out._43 = z;
    return out;
}

static void render(const Camera &camera, const std::vector<Node> &nodes) {
    std::printf("rendering %zu nodes, fovy %.1f\n", nodes.size(),
                2.0 * std::atan(1.0 / camera.projection[1][1]) * 180.0 / M_PI);
}

int main() {
    const float degrees = float(M_PI) / 180.0f;
    Camera camera;
    camera.view = glm::lookAt(glm::vec3(0, 2, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    camera.projection = glm::perspective(60 * degrees, 16.0f / 9.0f, 0.1f, 500.0f);
    D3DMATRIX d3d_projection = d3d_perspective_fov_lh(45 * degrees, 4.0f / 3.0f, 1.0f, 1000.0f);
    D3DMATRIX d3d_world = d3d_translation(10, 0, -5);

    glm::mat4 raw = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                    glm::rotate(glm::mat4(1.0f), 30 * degrees, glm::vec3(0, 0, 1)) *
                    glm::scale(glm::mat4(1.0f), glm::vec3(2, 3, 4));
    std::vector<Node> nodes = {
        {"ship", raw},
        {"turret", glm::translate(glm::mat4(1.0f), glm::vec3(0, 1.5f, 0)) *
                       glm::rotate(glm::mat4(1.0f), 45 * degrees, glm::vec3(0, 1, 0))},
        {"reflection", glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1))},
        {"shadow", glm::scale(glm::mat4(1.0f), glm::vec3(1, 0, 1))},
    };
    glm::mat4 sheared(1.0f);
    sheared[1][0] = 0.25f;

    Eigen::Affine3d rig = Eigen::Translation3d(0, 0, -2) *
                          Eigen::AngleAxisd(90 * M_PI / 180, Eigen::Vector3d::UnitX()) *
                          Eigen::Scaling(0.5, 0.5, 0.5);
    Eigen::Matrix4f bone = Eigen::Matrix4f::Identity();
    bone.block<3, 1>(0, 3) = Eigen::Vector3f(4, 5, 6);

    float vertex_colors[16];  // sixteen floats that are no transform
    for (int i = 0; i < 16; ++i) vertex_colors[i] = 0.1f * float(i);
    glm::mat4 corrupted = raw;
    corrupted[2][1] = NAN;

    render(camera, nodes);  // the demo stops here
    return int(sheared[0][0] + rig(0, 0) + bone(0, 0) + vertex_colors[1] + corrupted[0][0] +
               d3d_projection._11 + d3d_world._11) & 1;
}
