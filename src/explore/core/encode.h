#pragma once
// Byte encodings for files that a browser reads back (the HTML report's data, eval/html_report.h):
// gzip, which DecompressionStream("gzip") undoes, and base64, which a script can carry as a string.
#include <string>
#include <string_view>

namespace explore {

/// RFC 1952 gzip of `bytes` (zlib, best compression). Throws std::runtime_error if zlib fails.
std::string gzip_compress(std::string_view bytes);

/// Inverse of gzip_compress (the tests' round trip). Throws InputError for data that is not gzip.
std::string gzip_decompress(std::string_view gz);

/// RFC 4648 base64, standard alphabet, with padding.
std::string base64_encode(std::string_view bytes);

/// Inverse of base64_encode. Throws InputError for a length that is not a multiple of 4 or a character
/// outside the alphabet.
std::string base64_decode(std::string_view text);

}  // namespace explore
