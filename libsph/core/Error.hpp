#pragma once
// Description
//     The one exception type of libsph. Its message says where the problem is (file, line,
//     dictionary key) and what is expected; applications print it and exit non-zero.

#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//- Throw an Error with the given message
[[noreturn]] void fail(const std::string& message);

//- Levenshtein edit distance between two words
std::size_t editDistance(const std::string& a, const std::string& b);

//- The candidate closest to word by edit distance ("" if there are none)
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace sph
