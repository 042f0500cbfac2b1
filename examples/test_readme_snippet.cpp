// The README's Simbody snippet must be the compiled file, character for character, so that the
// README cannot show code that no longer builds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

TEST(Readme, SimbodySnippetMatchesTheCompiledFile) {
    const char* src = std::getenv("FSIM_SOURCE_DIR");
    ASSERT_NE(src, nullptr);
    const std::string readme = slurp(std::string(src) + "/README.md");
    const std::string file = slurp(std::string(src) + "/examples/snippets/add_fatiguing_muscles.cpp");
    ASSERT_FALSE(file.empty());
    const std::string open = "<!-- snippet: examples/snippets/add_fatiguing_muscles.cpp -->\n```cpp\n";
    const auto a = readme.find(open);
    ASSERT_NE(a, std::string::npos) << "README lost its snippet marker";
    const auto b = readme.find("```\n<!-- end snippet -->", a);
    ASSERT_NE(b, std::string::npos);
    EXPECT_EQ(readme.substr(a + open.size(), b - a - open.size()), file);
}
