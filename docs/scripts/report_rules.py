"""How docs/reproduction.md states a number beside the paper's: three
significant digits; a fit whose error exceeds its value is
"unconstrained (n points, m bounds)", and so is a parameter that shares
one term of the model with an unconstrained one; every row has its distance to the
paper's value in standard errors, and its reading follows that distance
("differs by X" beyond three standard errors, never "agrees").

Pure functions, tested by docs/scripts/test_report_rules.py."""
import math
import re

DIFFERS_BEYOND = 3.0  # standard errors


def sig3(x):
    """x with three significant digits ('n/a' for NaN or None)."""
    if x is None or x != x:
        return "n/a"
    if x == 0:
        return "0"
    return "%.3g" % x


def value_with_error(value, error):
    """'value +- error', both to three significant digits."""
    if error is None or error != error:
        return sig3(value)
    return "%s +- %s" % (sig3(value), sig3(error))


def unconstrained(value, error):
    """A fit whose error exceeds its value says nothing about it."""
    return error is not None and error == error and (abs(error) > abs(value) or math.isinf(error))


# Parameters that enter the model as one term: the collapse's finite-size
# term C L^-d (docs/reanalysis.md, collapse). Where one of them is free, the
# other follows it: d running away drags C over decades, and C consistent
# with 0 leaves d to anything, whatever the other's own error says.
ONE_TERM = (("C", "d"),)


def unconstrained_partners(fit):
    """{parameter: the unconstrained parameter it shares a term with} for
    the parameters of one fit, `fit` = {parameter: (value, error)}; a
    parameter unconstrained on its own error is not listed."""
    partners = {}
    for term in ONE_TERM:
        free = [p for p in term if p in fit and unconstrained(*fit[p])]
        for p in term:
            if p in fit and p not in free and free:
                partners[p] = free[0]
    return partners


def fit_detail(fit_points):
    """What a fit rests on: (points, bounds) of a collapse, or a text such
    as '4 logs'."""
    return fit_points if isinstance(fit_points, str) else "%d points, %d bounds" % tuple(fit_points)


def _unconstrained_text(fit_points, partner):
    return "unconstrained%s (%s)" % ("" if partner is None else " with " + partner, fit_detail(fit_points))


def fit_text(value, error, n_points, n_bounds, partner=None):
    """A fitted parameter as the report prints it (`partner`: the
    unconstrained parameter it shares a term with, if any)."""
    if value is None or value != value:
        return "no valid fit (%d points, %d bounds)" % (n_points, n_bounds)
    if partner is not None or unconstrained(value, error):
        return _unconstrained_text((n_points, n_bounds), partner)
    return "%s (%d points, %d bounds)" % (value_with_error(value, error), n_points, n_bounds)


_PAPER = re.compile(r"^\s*[~≈]?\s*([-+0-9.eE]+)\s*(?:\+-\s*([0-9.eE]+))?\s*$")


def paper_number(text):
    """(value, error) of a paper value written '2', '~2', '1e-5' or
    '1.3 +- 0.1' (error None where the paper gives none); None where the
    text is no number (a '-', or words)."""
    m = _PAPER.match(text)
    if not m:
        return None
    try:
        value = float(m.group(1))
    except ValueError:
        return None
    return value, (float(m.group(2)) if m.group(2) else None)


def distance(ours, error, paper_text):
    """(ours - paper) over the combined standard error (ours and the
    paper's, where it gives one); None where either side has no number or
    ours no error."""
    paper = paper_number(paper_text)
    if paper is None or ours is None or ours != ours or error is None or error != error:
        return None
    value, paper_error = paper
    combined = math.hypot(error, paper_error or 0.0)
    if combined == 0.0:
        return math.inf if ours != value else 0.0
    return (ours - value) / combined


def reading(ours, error, paper_text, fit_points=None, partner=None):
    """The reading column: 'differs by X (z s.e.)', 'within 3 s.e. (z s.e.)',
    'unconstrained' or why no distance can be given. `fit_points` =
    (n, bounds) for a fitted parameter, or a text of what its fit rests on
    ('4 logs'); `partner` as for fit_text."""
    if ours is None or ours != ours:
        return "no value"
    if fit_points is not None and (partner is not None or unconstrained(ours, error)):
        return _unconstrained_text(fit_points, partner)
    paper = paper_number(paper_text)
    if paper is None:
        return "no paper value to compare"
    if error is None or error != error:
        return "no error bar: differs by %s, unweighed" % signed(ours - paper[0])
    z = distance(ours, error, paper_text)
    if abs(z) > DIFFERS_BEYOND:
        return "differs by %s (%s s.e.)" % (signed(ours - paper[0]), sig3(z))
    return "within %g s.e. (%s s.e.)" % (DIFFERS_BEYOND, sig3(z))


def signed(x):
    return ("+" if x >= 0 else "") + sig3(x)


def mean_and_error(values):
    """(mean, standard error, n) over the values that are not NaN or None
    (error NaN for one value)."""
    v = [x for x in values if x is not None and x == x]
    if not v:
        return float("nan"), float("nan"), 0
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, float("nan"), 1
    return m, math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)), len(v)


def paired_difference(before, after):
    """(mean, standard error, pairs) of after[k] - before[k] over the keys both dicts have (each
    value a number, or a tuple whose first item is): the runs of one packing at two settings, whose
    packing-to-packing spread cancels."""
    keys = sorted(set(before) & set(after))
    first = lambda v: v[0] if isinstance(v, tuple) else v
    return mean_and_error([first(after[k]) - first(before[k]) for k in keys])


def _fit_of(parameters, name):
    """(value, error) of a parameter of a readings fit, (nan, nan) where absent."""
    return parameters.get(name, (float("nan"), float("nan")))


def _valid(parameters, exponent="nu"):
    value = _fit_of(parameters, exponent)[0]
    return value == value


def finite_size_term(parameters):
    """Whether a fit of eq. 2 measures its finite-size term C L^-d: both
    values constrained (an error below the value, neither dragged by the
    other: ONE_TERM)."""
    if not _valid(parameters):
        return False
    d_name = "d" if "d" in parameters else "d_fixed"
    fit = {"C": _fit_of(parameters, "C"), "d": _fit_of(parameters, d_name)}
    return d_name == "d" and not unconstrained(*fit["C"]) and not unconstrained(*fit["d"]) and \
        not unconstrained_partners(fit)


def eq2_reading(readings):
    """The reading of eq. 2 read several ways, for one field. `readings` =
    {"censored" | "values" | "d_fixed_1": {parameter: (value, error)},
    "power_law": [(N, {parameter: (value, error)}), ...] by size}. Says
    what each reading finds, how nu drifts with N under the power law
    alone, which reading the data support and whether the finite-size term
    is measured (a value, not a bound)."""
    parts = []
    censored, values, d_one = (readings.get(k, {}) for k in ("censored", "values", "d_fixed_1"))

    def minimum(parameters, d_name="d"):
        return "nu = %s, C = %s, d = %s" % tuple(
            value_with_error(*_fit_of(parameters, p)) for p in ("nu", "C", d_name))

    if not _valid(censored):
        parts.append("the censored fit (bounds as bounds) finds no valid minimum")
    elif finite_size_term(censored):
        parts.append("the censored fit finds %s" % minimum(censored))
    else:
        parts.append("the censored fit finds nu = %s with C L^-d unconstrained" %
                     value_with_error(*_fit_of(censored, "nu")))
    parts.append(("taking the bounds as values, %s" % minimum(values)) if _valid(values)
                 else "taking the bounds as values finds none")
    parts.append(("with d held at 1, nu = %s, C = %s" % tuple(value_with_error(*_fit_of(d_one, p)) for p in ("nu", "C")))
                 if _valid(d_one) else "with d held at 1, none")
    laws = [(n, p) for n, p in readings.get("power_law", []) if _valid(p) and not unconstrained(*_fit_of(p, "nu"))]
    if len(laws) >= 2:
        (n0, p0), (n1, p1) = laws[0], laws[-1]
        (a, ea), (b, eb) = _fit_of(p0, "nu"), _fit_of(p1, "nu")
        z = (b - a) / math.hypot(ea, eb) if math.hypot(ea, eb) > 0 else math.inf
        drift = "drifts" if abs(z) > DIFFERS_BEYOND else "does not drift beyond %g s.e." % DIFFERS_BEYOND
        parts.append("the power law alone gives nu = %s at N = %s and %s at N = %s: it %s (%s s.e.)" % (
            value_with_error(a, ea), n0, value_with_error(b, eb), n1, drift, sig3(z)))
    else:
        parts.append("the power law alone is constrained at %d size%s only" % (len(laws), "" if len(laws) == 1 else "s"))
    if finite_size_term(censored):
        verdict = "the data support eq. 2 with its finite-size term measured (a value, not a bound)"
    elif _valid(values):
        verdict = ("the data support eq. 2 only with bounds read as values, so its finite-size term is not "
                   "measured: it rests on lower bounds")
    else:
        verdict = "no reading of eq. 2 fits: the finite-size term is not measured"
    return "; ".join(parts) + ". So " + verdict + "."
