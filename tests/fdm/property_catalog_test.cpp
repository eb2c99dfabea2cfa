// The property catalogue: core names at their fixed indices, canonical names, validation, growth.
#include <catch2/catch.hpp>

#include <string>

#include "fdm/error.hpp"
#include "fdm/properties.hpp"

TEST_CASE("property catalogue: core names are canonical, valid and at their indices", "[fdm][properties]") {
  const fdm::PropertyCatalog catalog;
  const auto n = static_cast<std::size_t>(fdm::CoreProperty::Count);
  REQUIRE(catalog.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string name = fdm::to_string(static_cast<fdm::CoreProperty>(i));
    INFO(name);
    // The constructor inserts them without validation: this is what makes that safe.
    CHECK(fdm::is_valid_property_name(name));
    CHECK(fdm::canonical_property_name(name) == name);
    CHECK(catalog.name(static_cast<fdm::PropertyIndex>(i)) == name);
    CHECK(catalog.find(name) == static_cast<fdm::PropertyIndex>(i));
    CHECK_FALSE(catalog.referenced(static_cast<fdm::CoreProperty>(i)));
  }
}

TEST_CASE("property catalogue: interning canonicalises, validates and grows", "[fdm][properties]") {
  fdm::PropertyCatalog catalog;
  const std::size_t core = catalog.size();
  CHECK(catalog.intern(" /position/h-sl-ft ") == static_cast<fdm::PropertyIndex>(fdm::CoreProperty::PositionHSlFt));
  CHECK(catalog.referenced(fdm::CoreProperty::PositionHSlFt));
  const fdm::PropertyIndex a = catalog.intern("fcs/my-gain[0]/out", 2.5);
  CHECK(catalog.name(a) == "fcs/my-gain/out");
  CHECK(catalog.default_value(a) == 2.5);
  CHECK(catalog.intern("/fcs/my-gain/out") == a);
  CHECK(catalog.find("fcs/my-gain[0]/out") == a);
  CHECK(catalog.find("fcs/none") == fdm::kNoProperty);
  CHECK_THROWS_AS(catalog.intern("fcs//bad"), fdm::Error);
  CHECK_THROWS_AS(catalog.intern("fcs/bad[x]"), fdm::Error);
  CHECK_THROWS_AS(catalog.intern("fcs/sp ace"), fdm::Error);
  CHECK_THROWS_AS(catalog.intern(""), fdm::Error);
  CHECK_FALSE(fdm::is_valid_property_name("a/"));
  CHECK(fdm::is_valid_property_name("propulsion/engine[2]/thrust-lbs"));
  // Thousands of names (the open-addressing table grows several times): every one found again.
  for (int i = 0; i < 5000; ++i) catalog.intern("test/p" + std::to_string(i), i);
  CHECK(catalog.size() == core + 1 + 5000);
  for (int i = 0; i < 5000; ++i) {
    const fdm::PropertyIndex k = catalog.find("test/p" + std::to_string(i));
    REQUIRE(k != fdm::kNoProperty);
    CHECK(catalog.default_value(k) == i);
  }
  const fdm::PropertyCatalog copy = catalog;
  CHECK(copy.find("test/p4999") == catalog.find("test/p4999"));
}
