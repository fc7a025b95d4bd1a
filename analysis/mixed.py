"""Linear mixed models fitted as lme4's ``allFit`` would: every optimizer statsmodels
offers, and simpler random-effects structures when the richer ones cannot be fitted.

statsmodels' ``MixedLM.fit`` reports ``converged`` from the optimizer alone, and on data
whose participant variance is near zero (the additivity study's normalisation pins each
participant's range) an optimizer often stops early, or "converges" to different
log-likelihoods from one method to the next, or to an infinite one. So a fit counts only
when the optimizer converged, raised no "failed" ConvergenceWarning, and the
log-likelihood and estimates are finite; and a structure counts only when a second
optimizer confirms the best log-likelihood found (within :data:`LLF_TOLERANCE`). The
structures are tried in :data:`STRUCTURES` order, each with the optimizers in
:data:`OPTIMIZERS` order; the first structure whose models are all confirmed is used, and
every attempt is kept so a report can say what did not converge and why.

A fit on the boundary (a random-effect variance estimated as 0, lme4's "singular fit")
is a maximum-likelihood estimate like any other and is used; :attr:`MixedFit.boundary`
says so.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

#: optimizers tried in turn, as ``MixedLM.fit(method=[name])`` (one at a time, so that
#: statsmodels does not quietly fall back to another): L-BFGS first, then the
#: derivative-free Powell and Nelder-Mead, which cope best with a variance near 0 (and so
#: confirm a fit soonest), then BFGS and conjugate gradients
OPTIMIZERS = ("lbfgs", "powell", "nm", "bfgs", "cg")
#: two converged fits agree when their log-likelihoods differ by less than this
LLF_TOLERANCE = 0.01
#: a random-effect variance below this (in the outcome's units squared) is on the boundary
BOUNDARY = 1e-6


@dataclass(frozen=True)
class Structure:
    """A random-effects structure: its name in reports and MixedLM's arguments."""

    name: str
    re_formula: str
    vc_formula: dict | None = None


def structures(slope: str, label: str) -> tuple:
    """The structures tried, richest first: intercept and slope of the column ``slope``
    (called ``label`` in reports) per participant, correlated; the same uncorrelated
    (the slope as a variance component, as lme4's ``||``); the intercept alone.

    Parameters
    ----------
    slope : str
        The column of the fixed effect whose slope may vary per participant.
    label : str
        That column in words, for the reports.
    """
    return (Structure(f"intercept and slope of {label}, correlated", f"~{slope}"),
            Structure(f"intercept and slope of {label}, uncorrelated", "1", {slope: f"0 + {slope}"}),
            Structure("intercept only", "1"))


@dataclass(frozen=True)
class Attempt:
    """One fit: which model, structure and optimizer, and what came of it."""

    model: str
    structure: str
    optimizer: str
    converged: bool
    llf: float
    outcome: str


@dataclass(frozen=True)
class MixedFit:
    """The fits of one random-effects structure that converged, confirmed by a second
    optimizer (``fits``: model name -> statsmodels results; ``optimizers``: model name
    -> the optimizer used), or ``structure`` None when no structure could be fitted.
    ``attempts`` lists every fit tried, in order."""

    structure: Structure | None
    fits: dict = field(default_factory=dict)
    optimizers: dict = field(default_factory=dict)
    attempts: tuple = ()

    @property
    def boundary(self) -> bool:
        """Some random-effect variance of a used fit is (near) zero."""
        return any(_variances(r).min() < BOUNDARY for r in self.fits.values())

    def failed_attempts(self) -> list:
        return [a for a in self.attempts if not a.converged]

    def describe(self) -> str:
        """The structure and optimizers used, in words (or why none was)."""
        if self.structure is None:
            return (f"did not converge with any optimizer ({', '.join(OPTIMIZERS)}) or random-effects structure "
                    f"(the attempts are listed)")
        used = ", ".join(f"{m}: {o}" for m, o in self.optimizers.items())
        return (f"random effects: {self.structure.name}; optimizer ({used})"
                + ("; on the boundary (a random-effect variance is 0)" if self.boundary else ""))


def _variances(result) -> np.ndarray:
    return np.concatenate([np.diag(np.asarray(result.cov_re, float)), np.asarray(result.vcomp, float).ravel()])


def fit_one(formula: str, data, groups: str, structure: Structure, method: str):
    """One maximum-likelihood fit; returns (results or None, outcome in words).

    Parameters
    ----------
    formula : str
        The fixed effects, a patsy formula (``"rating ~ weight"``).
    data : pandas.DataFrame
        One row per observation, with the formula's columns and ``groups``.
    groups : str
        The column of the grouping factor (the participant).
    structure : Structure
        The random effects.
    method : str
        One optimizer of :data:`OPTIMIZERS`.
    """
    import statsmodels.formula.api as smf

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            model = smf.mixedlm(formula, data, groups=data[groups], re_formula=structure.re_formula,
                                vc_formula=structure.vc_formula)
            result = model.fit(reml=False, method=[method])
        except (np.linalg.LinAlgError, ValueError, ZeroDivisionError) as exc:
            return None, f"failed: {exc}"
    failed = [str(w.message) for w in caught if "failed" in str(w.message).lower()]
    if not result.converged or failed:
        return None, "did not converge" + (f" ({failed[-1]})" if failed else "")
    estimates = np.concatenate([np.asarray(result.fe_params, float), _variances(result), [result.scale]])
    if not np.isfinite(result.llf) or not np.all(np.isfinite(estimates)):
        return None, "did not converge (an infinite log-likelihood or estimate)"
    return result, f"converged, log-likelihood {result.llf:.4f}"


def _confirmed(formula, data, groups, structure, name, attempts):
    """The best converged fit of one model and structure once a second optimizer
    agrees with it, and its optimizer; (None, None) when none is confirmed."""
    converged = []
    for method in OPTIMIZERS:
        result, outcome = fit_one(formula, data, groups, structure, method)
        attempts.append(Attempt(name, structure.name, method, result is not None,
                                float(result.llf) if result is not None else np.nan, outcome))
        if result is None:
            continue
        converged.append((result, method))
        best = max(converged, key=lambda c: c[0].llf)
        if sum(abs(r.llf - best[0].llf) < LLF_TOLERANCE for r, _ in converged) >= 2:
            return best
    if converged:
        attempts.append(Attempt(name, structure.name, "all", False, np.nan,
                                "no two optimizers agree on the log-likelihood: not used"))
    return None, None


def fit_models(formulas: dict, data, groups: str, slope: str, label: str) -> MixedFit:
    """Fit every model of ``formulas`` (name -> formula, e.g. the full and the null model
    of a likelihood-ratio test, which need the same random effects) with the first
    structure of :func:`structures` for which all of them are confirmed.

    Parameters
    ----------
    formulas : dict
        Model name -> patsy formula of the fixed effects.
    data : DataFrame
        The observations, one row each, with the formulas' columns, ``groups`` and
        ``slope``.
    groups : str
        The column of the grouping factor (the participant).
    slope : str
        The numeric column whose slope may vary by group.
    label : str
        What that column is, in words (for the structures' names).

    Returns
    -------
    MixedFit
    """
    attempts = []
    for structure in structures(slope, label):
        fits, optimizers = {}, {}
        for name, formula in formulas.items():
            result, method = _confirmed(formula, data, groups, structure, name, attempts)
            if result is None:
                break
            fits[name], optimizers[name] = result, method
        else:
            return MixedFit(structure, fits, optimizers, tuple(attempts))
    return MixedFit(None, {}, {}, tuple(attempts))


def random_variance(result, data, slope: str) -> float:
    """The variance the random effects add to one observation, averaged over the data
    (Johnson 2014's extension of Nakagawa and Schielzeth's R² to random slopes).

    Parameters
    ----------
    result : statsmodels MixedLMResults
        A converged fit of a structure of :func:`structures`.
    data : pandas.DataFrame
        The data it was fitted to.
    slope : str
        The column whose slope varies per participant.
    """
    x = data[slope].to_numpy(float)
    cov = np.asarray(result.cov_re, float)
    var = cov[0, 0] + (2 * cov[0, 1] * x.mean() + cov[1, 1] * np.mean(x ** 2) if cov.shape[0] > 1 else 0.0)
    vcomp = np.asarray(result.vcomp, float).ravel()
    return float(var + (vcomp[0] * np.mean(x ** 2) if vcomp.size else 0.0))
