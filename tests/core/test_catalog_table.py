"""The catalog's table: every entry declares its family once, the family list is read off
the table, and every classifier's answer carries a family that has a sub-printer."""

import pytest

from debugger_common import catalog
from debugger_common.catalog import builtin

# template arguments and sizes that reach every classifier's answers (most give None)
ARGUMENTS = ["", "<float>", "<double>", "<4, 4, float, (glm::qualifier)0>",
             "<3, 4, double, (glm::qualifier)0>", "<float, 4, 4, 0, 4, 4>",
             "<double, 3, (Eigen::TransformTraits)2, 0>", "<float, 3, 18, 0>", "<float, 0>",
             "<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 0, Eigen::Stride<0, 0> >",
             "<Eigen::Quaternion<double, 0>, 0, Eigen::Stride<0, 0> >", "<float, 16>",
             "<std::array<double, 4>, 4>", "<float, 4, 4>", "<3, 3, float>"]
SIZES = [None, 16, 24, 32, 36, 48, 64, 72, 96, 128]


@pytest.mark.parametrize("name", sorted(catalog.BUILTIN))
def test_every_classifier_answers_with_its_entrys_family(name):
    declared = catalog.BUILTIN[name][0]
    answers = [catalog.classify(name + arguments, size)
               for arguments in ARGUMENTS for size in SIZES]
    found = [answer for answer in answers if answer is not None]
    assert found, "no template arguments or size here reach %s's classifier" % name
    assert {answer.family for answer in found} == {declared}
    assert declared in catalog.FAMILIES


@pytest.mark.parametrize("name", sorted(catalog.TYPEDEFS))
def test_every_typedef_answers_with_its_entrys_family(name):
    found = [catalog.classify_typedef(name, size) for size in SIZES]
    assert {answer.family for answer in found if answer is not None} == \
        {catalog.TYPEDEFS[name][0]}


def test_the_families_are_the_tables_and_nothing_else():
    assert set(catalog.FAMILIES) == set(catalog.TABLE) | set(catalog.TYPEDEF_TABLE) | {
        catalog.ARRAY_FAMILY, catalog.STRUCTURE_FAMILY, catalog.USER_FAMILY}
    assert len(set(catalog.FAMILIES)) == len(catalog.FAMILIES)
    assert catalog.classify("float[16]") is None  # arrays are classified by the adapters
    assert catalog.array_type("float", (4, 4)).family in catalog.FAMILIES
    catalog.register_user_type("^Mine$")
    try:
        assert catalog.classify("Mine").family in catalog.FAMILIES
    finally:
        catalog.clear_user_types()


def test_a_name_declared_under_two_families_is_refused():
    def classifier(arguments, size):
        return None
    with pytest.raises(ValueError, match="Twice is declared under one and two"):
        builtin._by_name({"one": {"Twice": classifier}, "two": {"Twice": classifier}})


def test_a_registration_empties_every_cache_made_by_the_registrations():
    cache = catalog.REGISTRATIONS.cache()
    cache["Mine"] = None
    assert catalog.classify("Mine") is None
    before = catalog.REGISTRATIONS.generation
    catalog.register_user_type("^Mine$")
    try:
        assert not cache and catalog.classify("Mine") is not None
        assert catalog.REGISTRATIONS.generation > before
    finally:
        catalog.clear_user_types()
    assert catalog.classify("Mine") is None
