// Scenario parameter validation: types, ranges, choices, unknown keys, --set parsing.
#include "core/error.hpp"
#include "io/parameters.hpp"

#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::io;

namespace {
std::vector<FieldSpec> specs() {
    return {
        {"sample.spheres", FieldType::Integer, "-", std::int64_t{100}, 2, 1e7, false, {}, "n"},
        {"contact.young_modulus", FieldType::Real, "Pa", 1.5e8, 0, 1e13, true, {}, "E"},
        {"capillary.mode",
         FieldType::String,
         "-",
         std::string("suction"),
         0,
         0,
         false,
         {"dry", "suction", "volume"},
         "mode"},
        {"output.fabric_strains",
         FieldType::RealList,
         "-",
         std::vector<double>{0, 0.03},
         0,
         1,
         false,
         {},
         "f"},
        {"sample.grading",
         FieldType::Table2,
         "-",
         std::string("log-uniform"),
         0,
         0,
         false,
         {"log-uniform"},
         "g"},
    };
}

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(Parameters, DefaultsAndOverrides) {
    Parameters p(specs());
    EXPECT_EQ(p.integer("sample.spheres"), 100);
    EXPECT_FALSE(p.is_set("sample.spheres"));
    p.load_string("[sample]\nspheres = 2000\n[contact]\nyoung_modulus = 2e8\n");
    EXPECT_EQ(p.integer("sample.spheres"), 2000);
    EXPECT_DOUBLE_EQ(p.real("contact.young_modulus"), 2e8);
    EXPECT_TRUE(p.is_set("sample.spheres"));
    p.apply_set("capillary.mode=dry");
    EXPECT_EQ(p.string("capillary.mode"), "dry");
    p.apply_set("contact.young_modulus=3");
    EXPECT_DOUBLE_EQ(p.real("contact.young_modulus"), 3.0);
}

TEST(Parameters, RejectsUnknownKeyNamingIt) {
    Parameters p(specs());
    auto m = message_of([&] { p.load_string("[sample]\nsphere = 3\n"); });
    EXPECT_NE(m.find("sample.sphere"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
    EXPECT_NE(m.find("sample.spheres"), std::string::npos) << "should list known keys: " << m;
}

TEST(Parameters, RejectsOutOfRangeWithRange) {
    Parameters p(specs());
    auto m = message_of([&] { p.apply_set("contact.young_modulus=-5"); });
    EXPECT_NE(m.find("contact.young_modulus"), std::string::npos) << m;
    EXPECT_NE(m.find("(0, 1e+13] Pa"), std::string::npos) << m;
    m = message_of([&] { p.apply_set("output.fabric_strains=[0.1, 2.0]"); });
    EXPECT_NE(m.find("output.fabric_strains"), std::string::npos) << m;
}

TEST(Parameters, RejectsWrongTypeAndBadChoice) {
    Parameters p(specs());
    auto m = message_of([&] { p.load_string("[sample]\nspheres = \"many\"\n"); });
    EXPECT_NE(m.find("expected an integer"), std::string::npos) << m;
    m = message_of([&] { p.apply_set("capillary.mode=wet"); });
    EXPECT_NE(m.find("\"dry\", \"suction\", \"volume\""), std::string::npos) << m;
    m = message_of([&] { p.load_string("[sample\nspheres=3"); });
    EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
    m = message_of([&] { p.apply_set("contact.young_modulus=nan"); });
    EXPECT_NE(m.find("outside the allowed range"), std::string::npos) << m;
}

// Found by the fuzzer (tests/fuzz): a message that quotes what the user wrote took its line
// breaks along (toml++ quotes the text it stopped at; a quoted TOML key or a string value may
// hold \n or \r), so "pendular: error: ..." ran over several lines. They come escaped.
TEST(Parameters, MessagesQuotingTheInputStayOneLine) {
    Parameters p(specs());
    auto m = message_of([&] { p.load_string("[sample]\nspheres = 3\nb = tru\n"); });
    EXPECT_NE(m.find("line 3"), std::string::npos) << m;
    EXPECT_NE(m.find("tru\\n"), std::string::npos) << "the newline it saw, escaped: " << m;
    m = message_of([&] { p.load_string("[sample]\n\"sph\\r\\neres\" = 3\n"); });
    EXPECT_NE(m.find("sample.sph\\r\\neres: unknown key"), std::string::npos) << m;
    m = message_of([&] { p.load_string("[capillary]\nmode = \"dr\\ty\\u0001\"\n"); });
    EXPECT_NE(m.find("\"dr\\ty\\x01\" is not allowed"), std::string::npos) << m;
    m = message_of([&] { p.apply_set("capillary.mode=we\rt"); });
    EXPECT_NE(m.find("capillary.mode"), std::string::npos) << m;
    for (const std::string& text :
         {m, message_of([&] { p.load_string("[sample]\nspheres = 3\nb = tru\n"); })})
        EXPECT_EQ(text.find_first_of("\n\r"), std::string::npos) << text;
}

TEST(Parameters, TableOrNameAndRoundTrip) {
    Parameters p(specs());
    EXPECT_EQ(p.table_name("sample.grading"), "log-uniform");
    p.load_string("[sample]\ngrading = [[2.5e-5, 0.0], [8e-5, 1.0]]\n");
    ASSERT_EQ(p.table("sample.grading").size(), 2u);
    EXPECT_EQ(p.table_name("sample.grading"), "");
    Parameters q(specs());
    q.load_string(p.to_toml(), "resolved");
    EXPECT_EQ(q.table("sample.grading"), p.table("sample.grading"));
    EXPECT_EQ(q.real_list("output.fabric_strains"), p.real_list("output.fabric_strains"));
    EXPECT_EQ(q.integer("sample.spheres"), p.integer("sample.spheres"));
}
