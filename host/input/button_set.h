// A set of device buttons numbered 1..256: wide enough for the SpaceMouse Enterprise's key
// numbers (docs/hid-devices.md §2.4), which go past the 32 that the serial decoders' masks carry.
// Header-only and dependency-free, so the sculpt core can use it without the input library.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>

namespace ballmouse::input {

class ButtonSet {
 public:
  static constexpr int kMaxButton = 256;   // buttons are numbered 1..kMaxButton
  static constexpr int kMaskButtons = 32;  // those a 32-bit mask carries

  constexpr ButtonSet() = default;

  // From a mask in which bit n - 1 is button n (the serial decoders', recordings' "mask").
  static constexpr ButtonSet from_mask(std::uint32_t mask) {
    ButtonSet set;
    set.words_[0] = mask;
    return set;
  }
  // Buttons 1..32 as such a mask; the ones above are left out.
  constexpr std::uint32_t low_mask() const { return static_cast<std::uint32_t>(words_[0]); }
  // Whether a button above 32 is pressed, one that low_mask() cannot carry.
  constexpr bool beyond_mask() const {
    return (words_[0] >> kMaskButtons) != 0 || words_[1] != 0 || words_[2] != 0 || words_[3] != 0;
  }

  // Numbers outside 1..kMaxButton are never pressed, and setting them changes nothing.
  constexpr bool test(int number) const {
    return valid(number) && (word(number) >> bit(number) & 1u) != 0;
  }
  constexpr ButtonSet& set(int number, bool pressed = true) {
    if (!valid(number)) return *this;
    if (pressed) {
      words_[index(number)] |= std::uint64_t{1} << bit(number);
    } else {
      words_[index(number)] &= ~(std::uint64_t{1} << bit(number));
    }
    return *this;
  }
  constexpr ButtonSet& reset(int number) { return set(number, false); }

  constexpr int count() const {
    int total = 0;
    for (std::uint64_t w : words_)
      for (; w != 0; w &= w - 1)
        ++total;
    return total;
  }
  constexpr bool any() const { return words_[0] | words_[1] | words_[2] | words_[3]; }
  constexpr bool none() const { return !any(); }
  // The highest pressed number, 0 when none is.
  constexpr int highest() const {
    for (int number = kMaxButton; number >= 1; --number)
      if (test(number)) return number;
    return 0;
  }

  // Those in this set and not in `other`: the newly pressed ones of an update.
  constexpr ButtonSet without(const ButtonSet& other) const {
    ButtonSet result;
    for (std::size_t i = 0; i < kWords; ++i)
      result.words_[i] = words_[i] & ~other.words_[i];
    return result;
  }
  constexpr ButtonSet& operator|=(const ButtonSet& other) {
    for (std::size_t i = 0; i < kWords; ++i)
      words_[i] |= other.words_[i];
    return *this;
  }
  friend constexpr ButtonSet operator|(ButtonSet a, const ButtonSet& b) { return a |= b; }
  friend constexpr bool operator==(const ButtonSet& a, const ButtonSet& b) {
    return a.words_ == b.words_;
  }
  friend constexpr bool operator!=(const ButtonSet& a, const ButtonSet& b) { return !(a == b); }

  // The pressed numbers, ascending: for (int n : set).
  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = int;
    using difference_type = std::ptrdiff_t;
    using pointer = const int*;
    using reference = int;

    constexpr const_iterator() = default;
    constexpr int operator*() const { return number_; }
    constexpr const_iterator& operator++() {
      number_ = set_->next_from(number_ + 1);
      return *this;
    }
    constexpr const_iterator operator++(int) {
      const_iterator before = *this;
      ++*this;
      return before;
    }
    friend constexpr bool operator==(const const_iterator& a, const const_iterator& b) {
      return a.number_ == b.number_;
    }
    friend constexpr bool operator!=(const const_iterator& a, const const_iterator& b) {
      return !(a == b);
    }

   private:
    friend class ButtonSet;
    constexpr const_iterator(const ButtonSet* set, int number) : set_(set), number_(number) {}
    const ButtonSet* set_ = nullptr;
    int number_ = kMaxButton + 1;
  };
  constexpr const_iterator begin() const { return const_iterator(this, next_from(1)); }
  constexpr const_iterator end() const { return const_iterator(this, kMaxButton + 1); }

 private:
  static constexpr std::size_t kWords = kMaxButton / 64;
  static constexpr bool valid(int number) { return number >= 1 && number <= kMaxButton; }
  static constexpr std::size_t index(int number) {
    return static_cast<std::size_t>(number - 1) / 64;
  }
  static constexpr unsigned bit(int number) { return static_cast<unsigned>(number - 1) % 64; }
  constexpr std::uint64_t word(int number) const { return words_[index(number)]; }
  // The first pressed number from `number` on, kMaxButton + 1 when there is none.
  constexpr int next_from(int number) const {
    while (number <= kMaxButton && !test(number))
      ++number;
    return number;
  }

  std::array<std::uint64_t, kWords> words_{};
};

// The buttons a view lists, so that a row never grows to 256: 1..`known` (those the device is
// known to have), 1..n for each `seen` button n of 1..32 (a serial device's buttons run on from
// 1), and each seen button above 32 alone (the Enterprise's key numbers are sparse).
constexpr ButtonSet buttons_to_list(const ButtonSet& seen, int known) {
  ButtonSet listed;
  for (int number = 1; number <= known; ++number)
    listed.set(number);
  for (const int number : seen) {
    if (number > ButtonSet::kMaskButtons) {
      listed.set(number);
      continue;
    }
    for (int below = 1; below <= number; ++below)
      listed.set(below);
  }
  return listed;
}

}  // namespace ballmouse::input
