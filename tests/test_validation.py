"""The validation plane and symmetric section (paper Sect. 5.1, Figs. exp and
compare_sections): Exp. A and Exp. B reach the same critical points, which lie on the
snap curves."""

from __future__ import annotations

import math

import pytest
import snaprs
from snaprs import validation


@pytest.mark.parametrize("d", [0.2, 0.8])
def test_exp_a_and_exp_b_agree_and_lie_on_the_snap_curve(d: float) -> None:
    theta_0 = validation.exp_a(d)
    # Exp. B from inside the curve towards the side of d
    d_b = validation.exp_b(theta_0, d_end=0.999 if d > 0.3 else 0.01)
    assert d_b == pytest.approx(d, abs=1e-6)
    assert validation.snap_curve_crossing(d) == pytest.approx(theta_0, abs=1e-6)


def test_the_symmetric_section_is_the_yellow_spot() -> None:
    ds = (0.413, 0.827)
    sec = validation.symmetric_section(ds)
    for d, th in zip(sec.d, sec.theta_S, strict=True):
        yellow = [s for s in snaprs.snap_curves(float(d), type2=False).yellow
                  if s.type == 1 and s.p == 0]
        assert len(yellow) == 1 and yellow[0].theta_A == pytest.approx(0.0, abs=1e-12)
        assert th == pytest.approx(abs(yellow[0].theta_S), abs=1e-7)
    assert sec.theta_S[0] > sec.theta_S[1] > 0
    assert len(validation.SYMMETRIC_D) == 11


def test_bad_arguments_are_domain_errors() -> None:
    with pytest.raises(snaprs.DomainError, match="d"):
        validation.exp_a(1.2)
    with pytest.raises(snaprs.DomainError, match="d_start"):
        validation.exp_b(1.0, d_start=0.5, d_end=0.5)
    assert math.isfinite(validation.exp_a(0.5))
