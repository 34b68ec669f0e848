#!/usr/bin/env python3
"""The instruction-set symbol check on made-up nm listings: it passes an object whose symbols
all carry its level (its namespace, renamed Eigen, its table) and names a weak standard-library
or Eigen template that another translation unit could also define."""
import sys

import check_isa_symbols

clean = """0000000000000000 V DW.ref.__gxx_personality_v0
0000000000000000 W ks_eigen_avx512::internal::queryCacheSizes(int&, int&, int&)
0000000000000b70 T ks::posture_detail::isa_avx512::minimum_mask(double const*, long)
0000000000000000 D ks::posture_detail::kPostureKernelsAvx512
"""
shared = """0000000000000000 W std::vector<double, std::allocator<double> >::_M_default_append(unsigned long)
0000000000000000 W Eigen::internal::queryCacheSizes(int&, int&, int&)
0000000000000b70 T ks::posture_detail::isa_avx2::minimum_mask(double const*, long)
"""


def expect(name, got, expected):
    ok = got == expected
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": {got}"))
    return ok


results = [
    expect("own symbols only", check_isa_symbols.foreign_in_listing(clean, "avx512"), []),
    expect("a shared template and another level's namespace",
           check_isa_symbols.foreign_in_listing(shared, "avx512"),
           ["std::vector<double, std::allocator<double> >::_M_default_append(unsigned long)",
            "Eigen::internal::queryCacheSizes(int&, int&, int&)",
            "ks::posture_detail::isa_avx2::minimum_mask(double const*, long)"]),
]
sys.exit(0 if all(results) else 1)
