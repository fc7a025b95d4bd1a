"""The simulated respondents of chapter 9, calibrated on the thesis's published values.

The thesis prints no element, component or case means (only Figs. 9.2, 9.3 and 9.6 and
their ANOVAs), so the respondents' means keep the figures' shapes as the text describes
them and take their spread from the published F values:

* elements (Fig. 9.2): the shape of :data:`studies.questionnaire.simulate.PV_MEANS` and
  the naive shifts :data:`~studies.questionnaire.simulate.PV_SHIFTS`, with e10 raised
  above e12 (9.4.1: internal consistency of facial actions is the experienced raters'
  most important element). Per group, each element's mean is split into its
  component's mean and its departure from it; the component part is scaled so the
  expected one-way F over the components is Fig. 9.3's, the departures so the expected F
  over the 18 elements is Fig. 9.2's. The pooled F values are not set: they come out.
* cases (Fig. 9.6, body): case 1 keeps its shape (8.3), case 3's expected rating is
  16% above case 2's (9.5.2), and case 2 is placed so the expected F over the three cases
  is the published one.
* the usefulness of the paradigm (9.5.1): its mean is set to 8.3; its SD (1.5, an SD
  printed as an SE) comes out of the noise.

Expected values account for rounding and clipping to the 1-10 scale: a rating is
``clip(round(mu + person + noise))``; its mean and variance are exact for that normal,
and the covariance of two ratings by one person is approximated by ``person_sd**2``
times the slopes of their expected ratings (:func:`expected_f`).

>>> m, v = rating_moments(5.5, 1.0, (1, 10))
>>> round(float(m), 3)
5.5
"""
from __future__ import annotations

import numpy as np
from scipy import optimize, stats
from motion_core.infrastructure.docs import fill_doc

SCALE = (1, 10)
#: 9.4.1 names e10 the experienced raters' most important element; the simulate module's
#: default puts e12 0.1 above it
SHAPE_FIXES = {"e10": 8.6}


def rating_moments(mu, sd: float, scale=SCALE):
    """Mean and variance of ``clip(round(N(mu, sd**2)), *scale)`` (arrays as ``mu``).

    Parameters
    ----------
    mu : float or array_like
        Latent means.
    sd : float
        The latent SD.
    scale : (int, int), default SCALE
        The rating scale's ends.
    """
    mu = np.atleast_1d(np.asarray(mu, float))[:, None]
    k = np.arange(scale[0], scale[1] + 1, dtype=float)
    upper = np.where(k == scale[1], np.inf, k + 0.5)
    lower = np.where(k == scale[0], -np.inf, k - 0.5)
    p = stats.norm.cdf((upper - mu) / sd) - stats.norm.cdf((lower - mu) / sd)
    mean = p @ k
    return mean, p @ k ** 2 - mean ** 2


@fill_doc
def expected_f(mu, levels, n: int, noise: float, person_sd: float, scale=SCALE) -> float:
    """The expected one-way F (ratings treated as independent) over ``levels`` (lists of
    item indices whose ratings a participant's score averages) when ``n`` respondents
    rate items of latent means ``mu``: E[MS between] / E[MS within], with E[MS between] =
    n var(level means) + (tr L - sum L / K) / (K - 1) and E[MS within] = tr L / K for the
    covariance L of one person's level scores.

    Parameters
    ----------
    mu : array_like
        Latent means of the items.
    levels : list of list of int
        The factor's levels, each the item indices a score averages.
    n : int
        Respondents.
    %(noise_person_sd)s
    scale : (int, int), default SCALE
        The rating scale's ends.
    """
    mu = np.asarray(mu, float)
    total = float(np.hypot(noise, person_sd))
    mean, var = rating_moments(mu, total, scale)
    h = 1e-3
    slope = (rating_moments(mu + h, total, scale)[0] - rating_moments(mu - h, total, scale)[0]) / (2 * h)
    cov = person_sd ** 2 * np.outer(slope, slope)
    np.fill_diagonal(cov, var)
    A = np.zeros((len(levels), len(mu)))
    for row, items in enumerate(levels):
        A[row, list(items)] = 1.0 / len(items)
    L, K = A @ cov @ A.T, len(levels)
    ms_within = np.trace(L) / K
    ms_between = n * np.var(A @ mean, ddof=1) + (np.trace(L) - L.sum() / K) / (K - 1)
    return float(ms_between / ms_within)


def latent_for_mean(target: float, sd: float, scale=SCALE) -> float:
    """The latent mean whose rounded, clipped rating has expectation ``target``.

    Parameters
    ----------
    target : float
        The expected rating wanted.
    sd : float
        The latent SD.
    scale : (int, int), default SCALE
        The rating scale's ends.
    """
    return float(optimize.brentq(lambda m: rating_moments(m, sd, scale)[0][0] - target, scale[0] - 10,
                                 scale[1] + 10))


@fill_doc
def calibrate_elements(shape: dict, components: dict, n: int, target_elements: float, target_components: float,
                       noise: float, person_sd: float) -> dict:
    """Latent element means of one group: ``shape``'s component means scaled about their
    mean and its departures within components scaled so the expected F over elements and
    over components are the targets. ``components``: component -> element ids.

    Parameters
    ----------
    shape : dict of str to float
        Element id -> its mean rating in the figure's shape.
    components : dict
        Component -> element ids.
    n : int
        Respondents of the group.
    target_elements : float
        The F over elements wanted.
    target_components : float
        The F over components wanted.
    %(noise_person_sd)s
    """
    ids = list(shape)
    mu = np.array([shape[i] for i in ids])
    groups = [[ids.index(i) for i in members] for members in components.values()]
    cm = np.array([mu[g].mean() for g in groups])
    grand = cm.mean()
    between, within = np.zeros_like(mu), np.zeros_like(mu)
    for c, g in enumerate(groups):
        between[g] = cm[c] - grand
        within[g] = mu[g] - cm[c]
    singles = [[k] for k in range(len(ids))]

    def latent(x):
        return grand + x[0] * between + x[1] * within

    def misfit(x):
        m = latent(x)
        return [expected_f(m, singles, n, noise, person_sd) / target_elements - 1,
                expected_f(m, groups, n, noise, person_sd) / target_components - 1]

    fit = optimize.least_squares(misfit, [1.0, 1.0], bounds=([0.0, 0.0], [20.0, 20.0]))
    return dict(zip(ids, latent(fit.x).round(4).tolist()))


@fill_doc
def calibrate_cases(case1: float, rise: float, n: int, target: float, noise: float, person_sd: float) -> dict:
    """Latent means of case1..case3: case 1 at ``case1``, case 3's expected rating
    ``rise`` (a fraction) above case 2's, case 2 placed so the expected F is ``target``.

    Parameters
    ----------
    case1 : float
        Case 1's latent mean.
    rise : float
        How much case 3's expected rating is above case 2's, a fraction.
    n : int
        Respondents.
    target : float
        The F over the cases wanted.
    %(noise_person_sd)s
    """
    sd = float(np.hypot(noise, person_sd))

    def means(t):
        above = (1 + rise) * rating_moments(t, sd)[0][0]
        return np.array([case1, t, latent_for_mean(min(above, SCALE[1] - 0.05), sd)])

    levels = [[0], [1], [2]]
    t = optimize.brentq(lambda t: expected_f(means(t), levels, n, noise, person_sd) - target, SCALE[0] - 3,
                        case1 - 0.5)
    return dict(zip(("case1", "case2", "case3"), means(t).round(4).tolist()))


@fill_doc
def calibrated_respondents(published, components: dict):
    """The :class:`~studies.questionnaire.simulate.RespondentModel` of chapter 9 (see the
    module); ``components``: component -> element ids of the significance block.

    Parameters
    ----------
    %(published)s
    components : dict
        Component -> element ids of the significance block (:func:`studies.reproduce.ch9.components`).
    """
    from studies.questionnaire.simulate import PV_MEANS, PV_SHIFTS, RespondentModel

    base = RespondentModel()
    noise, person_sd = base.noise, base.person_sd
    per_group = int(published.value("ch9_raters").value) // 2
    elements = [i for members in components.values() for i in members]
    shape = {"experienced": {i: SHAPE_FIXES.get(i, PV_MEANS[i]) for i in elements}}
    shape["naive"] = {i: m + PV_SHIFTS["naive"].get(i, 0.0) for i, m in shape["experienced"].items()}
    latent = {g: calibrate_elements(s, components, per_group, published.value(f"f9_2_anova_{g}").value,
                                    published.value(f"f9_3_anova_{g}").value, noise, person_sd)
              for g, s in shape.items()}
    cases = calibrate_cases(PV_MEANS["case1"], published.value("f9_6_body_case3_rise").value / 100,
                            int(published.value("ch9_case_raters").value), published.value("f9_6_anova_body").value,
                            noise, person_sd)
    usefulness = latent_for_mean(published.value("ch9_approval").value, float(np.hypot(noise, person_sd)))
    shifts = {i: round(latent["naive"][i] - latent["experienced"][i], 4) for i in elements}
    return RespondentModel(item_means={**latent["experienced"], "usefulness": round(usefulness, 4), **cases},
                           group_shifts={"naive": shifts}, p_comment=0.0)
