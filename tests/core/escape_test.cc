// XmlEscape (core/escape.h): the four characters that end XML text or a quoted attribute.
#include "core/escape.h"

#include <gtest/gtest.h>

namespace supportbench {
namespace {

TEST(XmlEscape, EscapesTheFourSpecialCharacters) {
  EXPECT_EQ(XmlEscape("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
  EXPECT_EQ(XmlEscape("&amp;"), "&amp;amp;");  // not idempotent: escape once
  EXPECT_EQ(XmlEscape("plain 'text' \xce\xb1"), "plain 'text' \xce\xb1");  // UTF-8 passes
  EXPECT_EQ(XmlEscape(""), "");
}

}  // namespace
}  // namespace supportbench
