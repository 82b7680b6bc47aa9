"""Unit tests of the search scripts' own logic (no FMU runs): `python3 -m unittest` from this
directory; `tests/tests/seatsim_cli.rs` runs them in CI."""
import unittest

import numpy as np

import per_operator_search as P
import aside_search as A
import shared_passive_search as S


class Scripts(unittest.TestCase):
    def test_the_unit_cube_maps_onto_the_bounds_and_back(self):
        params = P.PARAMS["passive"] + P.STRIBECK
        v = [2834, 2764, 7.48, 0.008, 0.0978, 0.043, 59.7, 0.018]
        self.assertTrue(np.allclose(P.decode(params, P.encode(params, v)), v, rtol=1e-12))
        lo = P.decode(params, np.zeros(len(params)))
        self.assertEqual(lo, [p[1] for p in params])

    def test_a_row_on_the_paper_costs_nothing_and_one_at_its_tolerance(self):
        self.assertEqual(P.row_cost(0.547, 48, 0.547, 48), 0)
        # At +10 % TFE_z the row is one tolerance out: 1, plus the steep part beyond 0.9.
        self.assertAlmostEqual(P.row_cost(0.547 * 1.1, 48, 0.547, 48), 1 + 200 * 0.1 ** 2)
        self.assertEqual(P.peak_cost(20, 1.45), 0)
        self.assertAlmostEqual(P.peak_cost(20, 1.35), 20)
        # `--floor`: the penalty starts below the floor instead of 1.40.
        self.assertEqual(P.peak_cost(200, 1.37, floor=1.36), 0)
        self.assertAlmostEqual(P.peak_cost(200, 1.31, floor=1.36), 200)

    def test_random_starts_stay_within_the_spread_and_follow_the_seed(self):
        start = [3206, 3206, 5, 0.006, 0.071, 0.045, 42, 0.02]
        a = P.random_starts(start, 5, 1, 1.5)
        self.assertEqual(len(a), 5)
        for s in a:
            r = np.array(s) / start
            self.assertTrue(np.all(r >= 1 / 1.5) and np.all(r <= 1.5))
        self.assertTrue(np.array_equal(a[0], P.random_starts(start, 1, 1, 1.5)[0]))
        self.assertFalse(np.array_equal(a[0], P.random_starts(start, 1, 2, 1.5)[0]))

    def test_fixed_replaces_only_its_own_names(self):
        f = S.parse_fixed("v_eps=0.004,r_free=0.046", S.FIXED)
        self.assertEqual(f, {"v_eps": 0.004, "r_free": 0.046, "v_st": S.FIXED["v_st"]})
        self.assertEqual(S.FIXED["v_eps"], 0.008)
        with self.assertRaises(ValueError):
            S.parse_fixed("c_d=1", S.FIXED)

    def test_a_row_set_aside_weighs_little_and_only_table1_rows_can_be(self):
        self.assertEqual(A.parse_aside("EM5:98,EM3:55"), {(5, 98), (3, 55)})
        with self.assertRaises(ValueError):
            A.parse_aside("EM4:98")
        # Each row one tolerance out in TFE_z (cost 1 + 200 * 0.1^2 = 3 each).
        for kind in ("semi-active", "active"):
            res = [(k, 1.1 * t, s) for k, (t, s) in P.PAPER[kind].items()]
            self.assertAlmostEqual(A.total(kind, res, set()), 6 * 3)
            self.assertAlmostEqual(A.total(kind, res, {(5, 98)}), 5 * 3 + A.ASIDE_WEIGHT * 3)
        # The gains are magnitudes here and negative in the FMUs.
        sets = P.set_args(A.PARAMS["semi-active"], [3000, 1556, 282, 23.2, 0.0637])
        self.assertIn("control.K_a1=-3000", sets)
        self.assertIn("control.a0_mr=282", sets)
        sets = P.set_args(A.PARAMS["active"], [19961, 2745, 4e-5, 0.0187, 18.9, 25.6, 0.063])
        k_i = [a for a in sets if a.startswith("seat.k_I=")]
        self.assertEqual(len(k_i), 1)
        self.assertAlmostEqual(float(k_i[0].split("=")[1]), 4e-6)
        self.assertIn("control.t_E=0.0187", sets)


if __name__ == "__main__":
    unittest.main()
