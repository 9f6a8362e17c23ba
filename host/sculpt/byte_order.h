// Little- and big-endian reads and appends of the scalar types mesh files store, independent of
// the host's byte order.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace ballmouse::sculpt {

enum class ByteOrder { little, big };

template <typename T>
T read_scalar(const char* bytes, ByteOrder order) {
  static_assert(std::is_arithmetic_v<T>);
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, bytes, sizeof(T));
  const bool host_little = std::endian::native == std::endian::little;
  if (host_little != (order == ByteOrder::little))
    for (size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

template <typename T>
void append_scalar(std::string& out, T value, ByteOrder order) {
  static_assert(std::is_arithmetic_v<T>);
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  const bool host_little = std::endian::native == std::endian::little;
  if (host_little != (order == ByteOrder::little))
    for (size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

}  // namespace ballmouse::sculpt
