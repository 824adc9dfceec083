#include "kleg/core/input/sha256.h"

#include <openssl/evp.h>

#include <stdexcept>

#include "kleg/core/modules/module_library.h"

namespace kleg {

std::string sha256Hex(const std::string& bytes) {
  // libcrypto is opened by the first hash, not at start: its load costs more
  // than the rest of kleg's own libraries together (core/modules).
  static auto* const digest_function = moduleFunction<decltype(EVP_Digest)>(KLEG_CRYPTO_LIBRARY, "EVP_Digest");
  static auto* const sha256 = moduleFunction<decltype(EVP_sha256)>(KLEG_CRYPTO_LIBRARY, "EVP_sha256");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (digest_function(bytes.data(), bytes.size(), digest, &length, sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL's SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) text += {hex[digest[i] >> 4], hex[digest[i] & 15]};
  return text;
}

}  // namespace kleg
