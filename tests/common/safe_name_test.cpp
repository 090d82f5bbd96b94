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
