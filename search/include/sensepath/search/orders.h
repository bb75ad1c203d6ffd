#pragma once
// The target orders a constrained-end search visits (thesis §2.2: every order, or a given one).

#include <string>
#include <vector>

namespace sensepath::search {

/// Every permutation of 0..n-1 in lexicographic order, or the one order `fixed` ("2,0,1"),
/// one at a time. Orders are made as they are asked for, never stored, so a search over n!
/// orders costs no memory and can stop after any order.
class OrderSequence {
 public:
  /// Throws InputError for a `fixed` that is not a permutation of 0..n-1.
  OrderSequence(const std::string& fixed, int n);
  /// How many orders (n! or 1), as a double: 21! does not fit in 64 bits.
  double size() const { return size_; }
  /// Puts the next order in `order`; false once every order has been given.
  bool Next(std::vector<int>* order);

 private:
  std::vector<int> current_;
  bool fixed_ = false, started_ = false, done_ = false;
  double size_ = 1.0;
};

/// Parses "2,0,1" (a permutation of 0..n-1); throws InputError naming the problem.
std::vector<int> ParseOrder(const std::string& text, int n);
std::string OrderToString(const std::vector<int>& order);
/// Whether `order` is digits and commas (the syntax of the planners' `order` option).
bool OrderSyntaxOk(const std::string& order, std::string* error);

}  // namespace sensepath::search
