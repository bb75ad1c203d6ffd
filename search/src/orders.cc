#include "sensepath/search/orders.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <sstream>

#include "sensepath/core/error.h"

namespace sensepath::search {

OrderSequence::OrderSequence(const std::string& fixed, int n) : fixed_(!fixed.empty()) {
  if (fixed_) {
    current_ = ParseOrder(fixed, n);
    return;
  }
  current_.resize(n);
  std::iota(current_.begin(), current_.end(), 0);
  for (int k = 2; k <= n; ++k) size_ *= k;
}

bool OrderSequence::Next(std::vector<int>* order) {
  if (done_) return false;
  if (started_ && (fixed_ || !std::next_permutation(current_.begin(), current_.end()))) {
    done_ = true;
    return false;
  }
  started_ = true;
  *order = current_;
  return true;
}

std::vector<int> ParseOrder(const std::string& text, int n) {
  std::vector<int> order;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size())
      throw InputError("order: '" + item + "' is not a target index");
    order.push_back(v);
  }
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(sorted.size()); ++i)
    if (sorted[i] != i || static_cast<int>(sorted.size()) != n)
      throw InputError("order '" + text + "' must be a permutation of 0.." + std::to_string(n - 1));
  if (static_cast<int>(order.size()) != n)
    throw InputError("order '" + text + "' must list all " + std::to_string(n) + " targets");
  return order;
}

std::string OrderToString(const std::vector<int>& order) {
  std::string s;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(order[i]);
  }
  return s;
}

bool OrderSyntaxOk(const std::string& order, std::string* error) {
  for (char c : order)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == ',')) {
      *error = "order must be target indices separated by commas, e.g. order=2,0,1";
      return false;
    }
  return true;
}

}  // namespace sensepath::search
