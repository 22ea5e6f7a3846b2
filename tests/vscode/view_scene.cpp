// What the Transform view test (test_view.py) shows: values built through glm's and Eigen's
// own APIs.  The test stops at `render`, shows main's values, steps out and over the line
// that moves `moving`.
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

// the planted anomaly of `instances` (mirrored); the test reads it from here
int planted = 637;
// the planted anomaly of `multitude` (mirrored): off the grid of its sample, one in every 5
int planted_far = 777777;
// many elements, held outside main's locals: GDB's DAP counts a local vector's children each
// time the Variables view shows it, which would time the Variables view, not the view
std::vector<glm::mat4> crowd, multitude;

__attribute__((noinline)) void render() { asm volatile(""); }

static glm::mat4 instance(int i) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(i % 10, (i / 10) % 10, i / 100));
    return glm::rotate(m, glm::radians(float(i % 90)), glm::vec3(0.0f, 1.0f, 0.0f));
}

static std::vector<glm::mat4> instances_of(int count) {
    std::vector<glm::mat4> out(count);
    for (int i = 0; i < count; ++i) out[i] = instance(i);
    return out;
}

int main() {
    const glm::mat4 one(1.0f);
    // first of the locals: their rows are in sight in the Variables view (the test times
    // moving's and right-clicks the others')
    glm::mat4 moving = glm::translate(one, glm::vec3(1, 0, 0));
    std::vector<glm::mat4> instances = instances_of(1000);
    instances[planted] = instance(planted) * glm::scale(one, glm::vec3(1, 1, -1));
    glm::mat4 raw = glm::translate(one, glm::vec3(1, 2, 3)) *
                    glm::rotate(one, glm::radians(30.0f), glm::vec3(0, 0, 1)) *
                    glm::scale(one, glm::vec3(2, 3, 4));
    glm::mat4 mirrored = glm::translate(one, glm::vec3(-2, 0, 1)) *
                         glm::scale(one, glm::vec3(1, -1, 1));
    glm::mat4 projection = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 1.0f, 10.0f);
    glm::mat4 box = glm::ortho(-2.0f, 2.0f, -1.0f, 1.0f, 0.5f, 5.0f);
    glm::mat4 view = glm::lookAt(glm::vec3(-3, 2, 4), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0));
    glm::quat spin = glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0));
    Eigen::Affine2d flat = Eigen::Translation2d(1, 1) * Eigen::Rotation2Dd(M_PI / 6) *
                           Eigen::Scaling(2.0, 1.0);
    glm::mat4 broken = raw;
    broken[2][1] = NAN;
    int counter = 7;  // no matrix
    crowd = instances_of(100000);
    multitude = instances_of(1000000);
    multitude[planted_far] = instance(planted_far) * glm::scale(one, glm::vec3(1, 1, -1));
    render();  // the test stops here
    moving = glm::translate(one, glm::vec3(4, 0, 0)) *
             glm::rotate(one, glm::radians(90.0f), glm::vec3(0, 0, 1));
    render();
    return int(raw[0][0] + mirrored[0][0] + projection[0][0] + box[0][0] + view[0][0] + spin.w +
               float(flat(0, 0)) + broken[0][0] + float(counter) + instances[1][0][0] +
               crowd[1][0][0] + multitude[1][0][0] + moving[0][0]) & 1;
}
