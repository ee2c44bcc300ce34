"""The run summary's first clear peak of the disk radius against scipy.signal.find_peaks (the reference the
summary used to import: 1 s of every job), on random series with and without flat tops."""

import numpy as np
import pytest
from scipy.signal import find_peaks

from solvers.transient.summary import first_prominent, local_maxima, prominence


@pytest.mark.parametrize("kind", ["walk", "levels"])
def test_local_maxima_and_first_prominent_peak_match_find_peaks(kind):
    rng = np.random.default_rng(3)
    for _ in range(1500):
        n = int(rng.integers(1, 80))
        # levels: few distinct values, so flat tops, flat valleys and flat ends are common
        x = rng.normal(size=n).cumsum() if kind == "walk" else rng.integers(0, 5, n).astype(float)
        found, props = find_peaks(x, prominence=0.0)
        np.testing.assert_array_equal(local_maxima(x), found)
        for i, p in zip(found, props["prominences"]):
            assert prominence(x, int(i)) == pytest.approx(p, abs=1e-12)
        least = float(rng.uniform(0.0, 3.0))
        ref, _ = find_peaks(x, prominence=least)
        assert first_prominent(x, least) == (int(ref[0]) if ref.size else None)


def test_a_peak_on_a_slope_has_the_prominence_of_its_dip():
    """A small bump on a rising slope is not prominent; the big maximum after it is."""
    x = np.array([0.0, 1.0, 2.0, 1.9, 3.0, 10.0, 0.0])
    assert list(local_maxima(x)) == [2, 5]
    assert prominence(x, 2) == pytest.approx(0.1)
    assert first_prominent(x, 1.0) == 5
    assert first_prominent(x, 20.0) is None
