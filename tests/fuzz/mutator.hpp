#pragma once
/// Mutator: turns corpus items into new fuzz inputs, deterministically from a seed. Byte
/// flips, insertions, deletions, duplications, splices between corpus items, interesting
/// numbers in place of numeric tokens, and line-level swaps of TOML keys and values.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pendular::fuzz {

class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    /// A text input: one corpus item with 1 to 4 mutations stacked (splices from `corpus`).
    std::string mutate_text(const std::vector<std::string>& corpus);
    /// A binary input: byte-level mutations only, and interesting 4- and 8-byte values written
    /// over random offsets (counts, sizes, doubles).
    std::string mutate_binary(const std::string& item, const std::vector<std::string>& corpus);
    /// One text mutation of `s` in place.
    void mutate_text_once(std::string& s, const std::vector<std::string>& corpus);

    /// Uniform in [0, n) (n > 0).
    std::size_t below(std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
    }
    /// True with probability p.
    bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

    /// Longest input a mutation may produce (bytes): keeps every input fast to parse.
    static constexpr std::size_t max_size = 64 * 1024;

private:
    void flip_bit(std::string& s);
    void set_byte(std::string& s);
    void insert_bytes(std::string& s);
    void delete_range(std::string& s);
    void duplicate_range(std::string& s);
    void splice(std::string& s, const std::vector<std::string>& corpus);
    void interesting_number(std::string& s);
    void swap_lines(std::string& s, const std::vector<std::string>& corpus);
    void swap_tokens(std::string& s);
    void overwrite_word(std::string& s);

    std::mt19937_64 rng_;
};

} // namespace pendular::fuzz
