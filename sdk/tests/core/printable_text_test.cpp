// printable_text_test.cpp — control characters and invalid UTF-8 made visible, valid UTF-8 kept
// (rlw/core/printable_text.hpp).
#include <string>

#include <gtest/gtest.h>

#include "rlw/core/printable_text.hpp"

namespace rlw {
namespace {

TEST(PrintableText, KeepsPrintableUtf8) {
  for (const std::string text : {"plain ascii ~!", "ΔT = 4.9 ms ± 0.1", "12.5 µm", "\xF0\x9F\x94\xA7 tool",
                                 "\xEF\xBF\xBD", "\xF4\x8F\xBF\xBF", ""}) {
    EXPECT_TRUE(isPrintableText(text)) << text;
    EXPECT_EQ(printableText(text), text);
  }
}

TEST(PrintableText, EscapesControlCharacters) {
  EXPECT_EQ(printableText("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(printableText(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(printableText("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(printableText("del\x7f"), "del\\x7f");
  EXPECT_EQ(printableText("c1 \xC2\x85 next line"), "c1 \\xc2\\x85 next line");  // U+0085, a C1 control
  EXPECT_FALSE(isPrintableText("a\nb"));
}

TEST(PrintableText, EscapesEveryByteOfAnInvalidSequence) {
  EXPECT_EQ(printableText("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printableText("\x80"), "\\x80");                  // a lone continuation byte
  EXPECT_EQ(printableText("\xC0\x80"), "\\xc0\\x80");          // overlong NUL
  EXPECT_EQ(printableText("\xE0\x80\x80"), "\\xe0\\x80\\x80"); // overlong
  EXPECT_EQ(printableText("\xED\xA0\x80"), "\\xed\\xa0\\x80"); // a surrogate
  EXPECT_EQ(printableText("\xF4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // beyond U+10FFFF
  EXPECT_EQ(printableText("\xF5\x80"), "\\xf5\\x80");
  EXPECT_EQ(printableText("ok\xCE"), "ok\\xce");               // truncated at the end (Δ is CE 94)
  EXPECT_EQ(printableText("\xCE\x94\xCE"), "Δ\\xce");
  const std::string escaped = printableText("\xff\n\x01");
  EXPECT_TRUE(isPrintableText(escaped));
  EXPECT_EQ(escaped.find('\n'), std::string::npos);
}

TEST(PrintableText, FindsTheFirstByteThatIsNotUtf8) {
  EXPECT_EQ(firstInvalidUtf8("ΔT\n\x01 ok"), std::string_view::npos);  // control characters are UTF-8
  EXPECT_EQ(firstInvalidUtf8("ab\xff"), 2U);
  EXPECT_EQ(firstInvalidUtf8("Δ\xCE"), 2U);
  EXPECT_EQ(firstInvalidUtf8("\xED\xA0\x80"), 0U);
}

}  // namespace
}  // namespace rlw
