#include "topofuzz/oracles/map_counts.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>
#include <tuple>

namespace topofuzz {

namespace {

__extension__ typedef __int128 Big;  // exact: the sums exceed 64 bits before Q does

/// Q(n, f, g) of Carrell and Chapuy (their recurrence refined by faces): with Q(0, 1, 0) = 1
/// and Q = 0 for a negative argument, for n >= 1
///   (n+1)/6 Q(n,f,g) = (2n-1)/3 [Q(n-1,f,g) + Q(n-1,f-1,g)]
///                    + (2n-3)(2n-2)(2n-1)/12 Q(n-2,f,g-1)
///                    + 1/2 sum over k+l = n, u+v = f, i+j = g (k,l,u,v >= 1, i,j >= 0) of
///                          (2k-1)(2l-1) Q(k-1,u,i) Q(l-1,v,j),
/// computed over a common denominator: Q = [4(2n-1)A + (2n-3)(2n-2)(2n-1)B + 6C] / (2(n+1)).
Big q(int n, int f, int g, std::map<std::tuple<int, int, int>, Big>& memo) {
  if (n < 0 || f < 0 || g < 0) return 0;
  if (n == 0) return (f == 1 && g == 0) ? 1 : 0;
  const auto key = std::make_tuple(n, f, g);
  if (auto it = memo.find(key); it != memo.end()) return it->second;
  const Big a = q(n - 1, f, g, memo) + q(n - 1, f - 1, g, memo);
  const Big b = q(n - 2, f, g - 1, memo);
  Big c = 0;
  for (int k = 1; k < n; ++k) {
    const int l = n - k;
    for (int u = 1; u < f; ++u)
      for (int i = 0; i <= g; ++i)
        c += Big{2 * k - 1} * (2 * l - 1) * q(k - 1, u, i, memo) * q(l - 1, f - u, g - i, memo);
  }
  const Big num =
      Big{4} * (2 * n - 1) * a + Big{2 * n - 3} * (2 * n - 2) * (2 * n - 1) * b + Big{6} * c;
  const Big den = Big{2} * (n + 1);
  if (num % den != 0) throw std::logic_error("rooted_maps: the recurrence left a fraction");
  const Big r = num / den;
  if (r > static_cast<Big>(UINT64_MAX)) throw std::overflow_error("rooted_maps: more than 64 bits");
  memo.emplace(key, r);
  return r;
}

}  // namespace

std::uint64_t rooted_maps(int edges, int faces, int genus) {
  std::map<std::tuple<int, int, int>, Big> memo;
  return static_cast<std::uint64_t>(q(edges, faces, genus, memo));
}

}  // namespace topofuzz
