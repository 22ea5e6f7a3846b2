"""debugger_common.walker against an in-memory stand-in for a debugger: every container form,
members through bases and anonymous structs, and the messages both debuggers show."""

import struct

import pytest

from debugger_common import catalog, walker
from debugger_common.commands import UsageError
from debugger_common.readout import Unreadable

MAT4 = catalog.classify("glm::mat<4, 4, float, (glm::qualifier)0>", 64)


class Type:
    def __init__(self, name, kind, size, target=None, fields=()):
        self.name, self.kind, self.size, self.target = name, kind, size, target
        self.fields = list(fields)  # (name, offset, type, is_base)


FLOAT = Type("float", None, 4)
MATRIX = Type("glm::mat4", "struct", 64, fields=[("value", 0, Type("col[4]", "array", 64), False)])
POINTER = Type("glm::mat4 *", "pointer", 8, MATRIX)
ANONYMOUS = Type("", "struct", 64, fields=[("local", 0, MATRIX, False)])
NODE = Type("Node", "struct", 80, fields=[("id", 0, Type("int", None, 4), False),
                                          (None, 16, ANONYMOUS, False)])
POSE = Type("Pose", "struct", 64, fields=[("world", 0, MATRIX, False)])
BONE = Type("Bone", "struct", 72, fields=[("Pose", 0, POSE, True),
                                          ("parent", 64, Type("int", None, 4), False)])


def libstdcxx_vector(element):
    pointer = Type(element.name + " *", "pointer", 8, element)
    impl = Type("_Vector_impl", "struct", 24, fields=[("_M_start", 0, pointer, False),
                                                      ("_M_finish", 8, pointer, False)])
    base = Type("_Vector_base", "struct", 24, fields=[("_M_impl", 0, impl, False)])
    return Type("std::vector<%s>" % element.name, "struct", 24, fields=[("", 0, base, True)])


def libcxx_vector(element):
    pointer = Type(element.name + " *", "pointer", 8, element)
    return Type("std::__1::vector<%s>" % element.name, "struct", 24, fields=[
        ("__begin_", 0, pointer, False), ("__end_", 8, pointer, False),
        ("__end_cap_", 16, pointer, False)])


def std_array(element, count):
    elements = Type("%s[%d]" % (element.name, count), "array", element.size * count, element)
    return Type("std::array<%s, %d>" % (element.name, count), "struct", elements.size,
                fields=[("_M_elems", 0, elements, False)])


class FakeTypes:
    """The walker's interface over Type objects and a dictionary of memory."""

    byte_order = "little"

    def __init__(self, memory=None):
        self.memory = memory or {}  # address -> bytes

    def kind(self, t):
        return t.kind

    def name(self, t):
        return t.name

    def size(self, t):
        return t.size

    def target(self, t):
        return t.target

    def fields(self, t):
        return t.fields

    def read(self, address, size):
        for start, data in self.memory.items():
            if start <= address and address + size <= start + len(data):
                return data[address - start:address - start + size]
        raise OSError("cannot access 0x%x" % address)

    def matrix_type(self, t):
        return MAT4 if t is MATRIX else None


def pointers(*addresses):
    return struct.pack("<%dQ" % len(addresses), *addresses)


def own(data):
    """A value's own bytes, as the adapters hand them over."""
    return lambda offset, size: data[offset:offset + size]


def test_a_c_array_in_memory_and_its_own_bytes():
    array = Type("glm::mat4[10]", "array", 640, MATRIX)
    found = walker.locate(FakeTypes(), array, 0x5000)
    assert (found.address, found.count, found.stride, found.element_type) == (0x5000, 10, 64, MATRIX)
    assert found.read_is_process and walker.locate(FakeTypes(), array, 0x5000, count=3).count == 3
    data = bytes(range(256)) * 3
    history = walker.locate(FakeTypes(), array, None, own(data[:640]))
    assert not history.read_is_process and history.count == 10
    assert history.read(history.address + 64, 4) == data[64:68]


@pytest.mark.parametrize("vector", [libstdcxx_vector, libcxx_vector])
def test_std_vector_of_either_library(vector):
    types = FakeTypes({0x1000: pointers(0x8000, 0x8000 + 5 * 64, 0)})
    found = walker.locate(types, vector(MATRIX), 0x1000)
    assert (found.address, found.count, found.stride, found.element_type) == (0x8000, 5, 64, MATRIX)
    assert walker.locate(types, vector(MATRIX), 0x1000, count=2).count == 2
    assert walker.locate(types, vector(MATRIX), 0x1000, count=9).count == 5
    backwards = FakeTypes({0x1000: pointers(0x8000 + 640, 0x8000, 0)})
    assert walker.locate(backwards, vector(MATRIX), 0x1000).count == -10  # scan says: garbage
    history = walker.locate(FakeTypes(), vector(MATRIX), None, own(pointers(0x8000, 0x8040, 0)))
    assert (history.address, history.count, history.read_is_process) == (0x8000, 1, True)


def test_a_vector_whose_header_cannot_be_read_is_one_marker():
    with pytest.raises(Unreadable) as raised:
        walker.locate(FakeTypes(), libstdcxx_vector(MATRIX), 0x1000)
    assert str(raised.value) == "<matrix: cannot read 8 bytes at 0x1000>"


def test_std_array_in_memory_and_in_a_history_value():
    found = walker.locate(FakeTypes(), std_array(MATRIX, 4), 0x2000)
    assert (found.address, found.count, found.element_type) == (0x2000, 4, MATRIX)
    history = walker.locate(FakeTypes(), std_array(MATRIX, 4), None, own(bytes(256)))
    assert history.count == 4 and not history.read_is_process


def test_a_pointer_with_a_count_and_without():
    types = FakeTypes({0x3000: pointers(0x9000)})
    found = walker.locate(types, POINTER, 0x3000, count=12)
    assert (found.address, found.count, found.element_type) == (0x9000, 12, MATRIX)
    # the bytes the debugger holds win over memory at the address (a computed pointer)
    assert walker.locate(types, POINTER, 0x3000, own(pointers(0x9100)), count=1).address == 0x9100
    with pytest.raises(UsageError) as raised:
        walker.locate(types, POINTER, 0x3000)
    assert str(raised.value) == \
        "matrix scan: glm::mat4 * is a pointer: give the element count with --count N"
    with pytest.raises(UsageError) as raised:
        walker.locate(types, POINTER, 0x3000, command="$matrix_count_nonfinite")
    assert str(raised.value).startswith("$matrix_count_nonfinite: glm::mat4 * is a pointer")


@pytest.mark.parametrize("value_type", [MATRIX, FLOAT, Type("std::array<int, 0>", "struct", 1)])
def test_what_is_no_container(value_type):
    with pytest.raises(UsageError) as raised:
        walker.locate(FakeTypes(), value_type, 0x1000)
    assert str(raised.value) == \
        "matrix scan: %s is no array, std::array, std::vector or pointer" % value_type.name


def container_of(element):
    return walker.Container(0x8000, 5, element, element.size, None)


def test_element_matrix_of_matrices_and_of_a_member():
    types = FakeTypes()
    assert walker.element_matrix(types, container_of(MATRIX), None) == (
        MAT4, 0, "glm::mat4 (float32, column-major)")
    assert walker.element_matrix(types, container_of(BONE), "world") == (
        MAT4, 0, "Bone, field world (float32, column-major)")  # inherited


def test_a_member_inside_an_anonymous_struct():
    assert walker.element_matrix(FakeTypes(), container_of(NODE), "local") == (
        MAT4, 16, "Node, field local (float32, column-major)")
    assert walker.member_offset(FakeTypes(), NODE, "local") == 16


def test_a_missing_member_names_the_type_that_lacks_it():
    with pytest.raises(UsageError) as raised:
        walker.element_matrix(FakeTypes(), container_of(NODE), "nope")
    assert str(raised.value) == "matrix scan: Node has no member nope"
    with pytest.raises(UsageError) as raised:
        walker.element_matrix(FakeTypes(), container_of(BONE), "world.nope")
    assert str(raised.value) == "matrix scan: glm::mat4 has no member nope"
    assert walker.member_offset(FakeTypes(), NODE, "local.nope") is None


def test_an_element_or_member_that_is_no_matrix():
    with pytest.raises(UsageError) as raised:
        walker.element_matrix(FakeTypes(), container_of(NODE), None)
    assert str(raised.value) == ("matrix scan: element type Node is no matrix type (see `help "
                                 "matrix`, `matrix register`; --field MEMBER picks a member)")
    with pytest.raises(UsageError) as raised:
        walker.element_matrix(FakeTypes(), container_of(BONE), "parent")
    assert str(raised.value).startswith("matrix scan: member parent of Bone is no matrix type")


def test_own_members_hide_a_bases_and_paths_add_up():
    shadow = Type("Shadow", "struct", 200, fields=[("Pose", 0, POSE, True),
                                                   ("world", 64, MATRIX, False)])
    assert walker.member(FakeTypes(), shadow, "world") == (64, MATRIX)
    outer = Type("Outer", "struct", 300, fields=[("pad", 0, FLOAT, False),
                                                 ("bone", 8, BONE, False)])
    assert walker.member_path(FakeTypes(), outer, "bone.world") == (8, MATRIX)
    assert walker.member_offset(FakeTypes(), outer, "bone.parent") == 72


def test_catalog_members_resolve_through_the_walker():
    quaternion = Type("glm::quat", "struct", 16, fields=[
        (None, 0, Type("", "struct", 16, fields=[(name, 4 * index, FLOAT, False)
                                                 for index, name in enumerate("xyzw")]), False)])
    glm_quat = catalog.classify("glm::qua<float, (glm::qualifier)0>", 16)
    resolved = catalog.resolve(glm_quat,
                               lambda path: walker.member_offset(FakeTypes(), quaternion, path))
    assert resolved.elements == (12, 0, 4, 8)  # w, x, y, z


def test_an_element_type_only_declared_is_the_incomplete_marker():
    """A catalog type the debug info only declares has size 0: the scan says what print
    says, with the hint for the compiler (its producer), not `element size 0`."""
    from debugger_common import readout
    declared = Type("osg::Matrixf", "struct", 0)

    class Declared(FakeTypes):
        def matrix_type(self, t):
            return catalog.incomplete(catalog.classify("osg::Matrixf", None))

        def incomplete_message(self, t):
            return readout.incomplete_message(["GNU C++17 12.2.0 -mtune=generic -g -O0"])
    pointer = Type("osg::Matrixf *", "pointer", 8, declared)
    container = walker.locate(Declared({0x100: pointers(0x5000)}), pointer, 0x100,
                              count=64)
    with pytest.raises(Unreadable) as raised:
        walker.element_matrix(Declared(), container, None)
    assert str(raised.value) == "<matrix: %s>" % readout.INCOMPLETE_DECLARED


@pytest.mark.parametrize("producers, expected", [
    (["Debian clang version 14.0.6"], "incomplete type: build with -fstandalone-debug"),
    (["GNU C++17 12.2.0 -mtune=generic -march=x86-64 -g -O0"],
     "incomplete type: no definition in its debug info (g++ writes a class with a vtable only "
     "where its vtable is: build with -femit-class-debug-always; else the program only "
     "declares it)"),
    (["GNU C17 12.2.0", "GNU C++17 12.2.0"], "incomplete type: no definition in its debug info "
     "(g++ writes a class with a vtable only where its vtable is: build with "
     "-femit-class-debug-always; else the program only declares it)"),
    (["clang version 16.0.6", "GNU C++17 12.2.0"], None),  # both: each one's cause
    ([], None), (["rustc version 1.63.0"], None)])
def test_the_incomplete_hint_follows_the_producer(producers, expected):
    from debugger_common import readout
    assert readout.incomplete_message(producers) == (expected or readout.INCOMPLETE_UNKNOWN)


def test_matrices_behind_a_data_pointer_are_not_scanned():
    mat = Type("cv::Mat", "struct", 96)

    class Mats(FakeTypes):
        def matrix_type(self, t):
            return catalog.classify("cv::Mat", 96)
    with pytest.raises(UsageError) as raised:
        walker.element_matrix(Mats(), container_of(mat), None)
    assert str(raised.value) == ("matrix scan: the numbers of cv::Mat are where its data "
                                 "pointer points, not in the element: print each one")
