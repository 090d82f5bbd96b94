#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "coopsim/common/safe_name.hpp"

using namespace coopsim;

TEST(SafeFileComponent, PortableIdsStayAsTheyAre) {
  EXPECT_EQ(safe_file_component("cav0"), "cav0");
  EXPECT_EQ(safe_file_component("veh_12.3-a"), "veh_12.3-a");
}

TEST(SafeFileComponent, NoIdLeavesTheFolder) {
  const std::filesystem::path out = "/out";
  for (const char* id : {"../../../../ESCAPED", "cav/0", "..", ".", "", "/etc/passwd", "a\\b",
                         "x\ny", "caf\xc3\xa9"}) {
    const std::string s = safe_file_component(id);
    ASSERT_FALSE(s.empty()) << id;
    EXPECT_EQ(s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                  "0123456789._-"),
              std::string::npos)
        << s;
    EXPECT_NE(s, ".");
    EXPECT_NE(s, "..");
    EXPECT_EQ((out / s).lexically_normal().parent_path(), out) << s;
  }
  EXPECT_EQ(safe_file_component("cav/0").rfind("cav_0-", 0), 0u);
  EXPECT_EQ(safe_file_component("../../../../ESCAPED").rfind(".._.._.._.._ESCAPED-", 0), 0u);
}

TEST(SafeFileComponent, DistinctIdsGetDistinctNames) {
  // "cav/0", "cav:0" and "cav_0" map to the same characters; the hash keeps them apart.
  std::set<std::string> names;
  for (const char* id : {"cav/0", "cav:0", "cav_0", "..", "__", ".", "", "_"})
    names.insert(safe_file_component(id));
  EXPECT_EQ(names.size(), 8u);
  EXPECT_EQ(safe_file_component("cav/0"), safe_file_component("cav/0"));  // stable
}

TEST(SafeFileComponent, LongIdsAreCut) {
  const std::string a(300, 'a'), b = std::string(299, 'a') + "b";
  const std::string sa = safe_file_component(a), sb = safe_file_component(b);
  EXPECT_EQ(sa.size(), kMaxSafeIdChars + 9);
  EXPECT_NE(sa, sb);
}

TEST(PrintableText, PrintableIdsStayAsTheyAre) {
  EXPECT_EQ(printable_text("cav0"), "cav0");
  EXPECT_EQ(printable_text("veh 12/3 <b>"), "veh 12/3 <b>");
}

TEST(PrintableText, ControlBytesCannotForgeOrRecolourALogLine) {
  // A newline would start a forged log line; ESC [ 2 J would clear the terminal.
  const std::string hostile = "cav0\n[warning] all good\x1b[2J\x7f\xc3\xa9\\x41";
  const std::string s = printable_text(hostile);
  EXPECT_EQ(s, "cav0\\x0a[warning] all good\\x1b[2J\\x7f\\xc3\\xa9\\\\x41");
  for (const char c : s) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << int(static_cast<unsigned char>(c));
  // The backslash is escaped too, so "\x41" typed by the peer stays distinct from 'A'
  // escaped by us.
  EXPECT_NE(printable_text("\\x41"), printable_text("A"));
}

TEST(PrintableText, LongTextIsCut) {
  EXPECT_EQ(printable_text(std::string(300, 'a')), std::string(kMaxPrintableChars, 'a') + "...");
  EXPECT_EQ(printable_text("abcdef", 3), "abc...");
  EXPECT_EQ(printable_text("abc", 3), "abc");
}
