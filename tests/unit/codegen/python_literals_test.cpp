// Numbers and strings as Python literals: repr-exact floats, and strings that only ever hold
// printable ASCII between their quotes.
#include "codegen/python_literals.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace rcl {
namespace {

TEST(PythonFloatLiteral, SpellsNumbersAsPythonRepr) {
  // Expected texts are what CPython's repr() prints for the same double.
  EXPECT_EQ(pythonFloatLiteral(0), "0.0");
  EXPECT_EQ(pythonFloatLiteral(1), "1.0");
  EXPECT_EQ(pythonFloatLiteral(90), "90.0");
  EXPECT_EQ(pythonFloatLiteral(0.25), "0.25");
  EXPECT_EQ(pythonFloatLiteral(0.1), "0.1");
  EXPECT_EQ(pythonFloatLiteral(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(pythonFloatLiteral(2.5), "2.5");
  EXPECT_EQ(pythonFloatLiteral(1000000), "1000000.0");
  EXPECT_EQ(pythonFloatLiteral(1e15), "1000000000000000.0");
  EXPECT_EQ(pythonFloatLiteral(1234567890123456.0), "1234567890123456.0");
  EXPECT_EQ(pythonFloatLiteral(1e16), "1e+16");
  EXPECT_EQ(pythonFloatLiteral(12345678901234567890.0), "1.2345678901234567e+19");
  EXPECT_EQ(pythonFloatLiteral(1e100), "1e+100");
  EXPECT_EQ(pythonFloatLiteral(0.0001), "0.0001");
  EXPECT_EQ(pythonFloatLiteral(0.00012), "0.00012");
  EXPECT_EQ(pythonFloatLiteral(0.00001), "1e-05");
  EXPECT_EQ(pythonFloatLiteral(1.5e-7), "1.5e-07");
  EXPECT_EQ(pythonFloatLiteral(5e-324), "5e-324");
  EXPECT_EQ(pythonFloatLiteral(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
}

TEST(PythonFloatLiteral, InfinityNegativesAndNaN) {
  EXPECT_EQ(pythonFloatLiteral(std::numeric_limits<double>::infinity()), "1e999");
  EXPECT_EQ(pythonFloatLiteral(-1.5), "(-1.5)");
  EXPECT_EQ(pythonFloatLiteral(-0.0), "(-0.0)");
  EXPECT_EQ(pythonFloatLiteral(-std::numeric_limits<double>::infinity()), "(-1e999)");
  EXPECT_EQ(pythonFloatLiteral(std::nan("")), "");
}

TEST(PythonFloatLiteral, EveryLiteralReadsBackAsTheSameDouble) {
  for (double value : {0.1, 1.0 / 3.0, 2.0 / 3.0, 123.456, 9007199254740993.0, 1e-5, 6.02e23, 4.35,
                       0.3, 100.0, 1e22, 1e21}) {
    const std::string text = pythonFloatLiteral(value);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
    EXPECT_TRUE(text.find('.') != std::string::npos || text.find('e') != std::string::npos)
        << text << " would be a Python int";
  }
}

TEST(PythonStringLiteral, EscapesQuotesBackslashesAndLineBreaks) {
  EXPECT_EQ(pythonStringLiteral(""), R"("")");
  EXPECT_EQ(pythonStringLiteral("bottle"), R"("bottle")");
  EXPECT_EQ(pythonStringLiteral("say \"hi\" 'there'"), R"("say \"hi\" 'there'")");
  EXPECT_EQ(pythonStringLiteral("a\\b"), R"("a\\b")");
  EXPECT_EQ(pythonStringLiteral("l1\nl2\tt\rr"), R"("l1\nl2\tt\rr")");
  EXPECT_EQ(pythonStringLiteral("\\x41\\u0041\\n"), R"("\\x41\\u0041\\n")");
  EXPECT_EQ(pythonStringLiteral("\"\"\""), R"("\"\"\"")");
  EXPECT_EQ(pythonStringLiteral("'''"), R"("'''")");
  EXPECT_EQ(pythonStringLiteral("{x} %s # not a comment"), R"("{x} %s # not a comment")");
}

TEST(PythonStringLiteral, InjectionStaysInsideTheLiteral) {
  EXPECT_EQ(pythonStringLiteral(R"("); import os; os.system("x"); (")"),
            R"("\"); import os; os.system(\"x\"); (\"")");
  EXPECT_EQ(pythonStringLiteral("x\"\nimport os\n\""), R"("x\"\nimport os\n\"")");
}

TEST(PythonStringLiteral, ControlAndNonAsciiCharactersAreEscaped) {
  EXPECT_EQ(pythonStringLiteral(std::string("a\0b", 3)), R"("a\x00b")");
  EXPECT_EQ(pythonStringLiteral("\x01\x1b\x1f\x7f"), R"("\x01\x1b\x1f\x7f")");
  EXPECT_EQ(pythonStringLiteral("caf\xC3\xA9"), R"("caf\xe9")");         // é
  EXPECT_EQ(pythonStringLiteral("\xC2\x85"), R"("\x85")");               // NEL
  EXPECT_EQ(pythonStringLiteral("\xE2\x80\xA8"), R"("\u2028")");         // LINE SEPARATOR
  EXPECT_EQ(pythonStringLiteral("\xE2\x80\xAE"), R"("\u202e")");         // RLO override
  EXPECT_EQ(pythonStringLiteral("\xE6\x9D\xAF"), R"("\u676f")");         // 杯
  EXPECT_EQ(pythonStringLiteral("\xEF\xBB\xBF"), R"("\ufeff")");         // BOM
  EXPECT_EQ(pythonStringLiteral("\xF0\x9F\x98\x80"), R"("\U0001f600")"); // 😀
  EXPECT_EQ(pythonStringLiteral("\xF4\x8F\xBF\xBF"), R"("\U0010ffff")");
}

TEST(PythonStringLiteral, InvalidUtf8BecomesReplacementCharacter) {
  EXPECT_EQ(pythonStringLiteral("a\xFF"
                                "b"),
            R"("a\ufffdb")");
  EXPECT_EQ(pythonStringLiteral("\xC3"), R"("\ufffd")");                     // truncated
  EXPECT_EQ(pythonStringLiteral("\xED\xA0\x80"), R"("\ufffd\ufffd\ufffd")"); // a surrogate
  EXPECT_EQ(pythonStringLiteral("\xC0\xAF"), R"("\ufffd\ufffd")");           // overlong '/'
}

TEST(PythonStringLiteral, OutputIsAlwaysPrintableAscii) {
  std::string every;
  for (int b = 0; b < 256; ++b) {
    every += static_cast<char>(b);
  }
  every += "\xF0\x9F\x98\x80\xE2\x80\xA8";
  const std::string text = pythonStringLiteral(every);
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    EXPECT_TRUE(u >= 0x20 && u < 0x7F) << "byte " << static_cast<int>(u);
  }
  EXPECT_EQ(text.front(), '"');
  EXPECT_EQ(text.back(), '"');
}

} // namespace
} // namespace rcl
