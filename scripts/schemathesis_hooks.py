"""schemathesis hooks of the test command (service issue, defect 7).

Every request the spec allows must be served, or refused by a rule the spec states in
words where JSON Schema cannot say it: rules that compare values with each other or
with the computation's budget, or that read the content of a measured curve or film.
`positive_data_served_or_refused_by_a_stated_rule` replaces schemathesis's
`positive_data_acceptance` with exactly that: a schema-valid request answered other
than 2xx, or 422 for a reason not in STATED_RULES, fails. 503 `Busy` (a full queue,
`Retry-After`) is load, not a refusal.

    SCHEMATHESIS_HOOKS=scripts.schemathesis_hooks schemathesis run … \
      --checks all --exclude-checks positive_data_acceptance
"""

import re

import schemathesis
from schemathesis.specs.openapi.checks import requires_case_meta, skips_on_unexpected_http_status

# Each: (the rule as the spec states it, a pattern of the server's message for it).
STATED_RULES = [
    ("a request too large for one computation is refused before computing, naming the estimate",
     r"would (record|take) about .*(may|can) (record|take) at most|fixed steps in all .*at most .* per sweep"
     r"|points requested; at most .* per sweep|would execute .* steps .* at most"),
    ("an elastic target: diameter_m and density_kg_m3 together make it a granule, one without the other is refused",
     r"is required (with|for a granule partner \(with) (density_kg_m3|diameter_m)"),
    ("s_pl,1 below half the granule diameter", r"below half the granule diameter"),
    ("a preset's route-B modulus needs a target stiff enough for it to come out positive",
     r"^-?[0-9.e+-]+ is out of range: a finite number > 0$"),
    ("a law's option that applies to another unloading (unloading_stiffness_n_per_m with hertzian unloading)",
     r"applies to (the )?(linear|power) unloading only"),
    ("max_drops below valid_drops", r"is fewer than valid_drops"),
    ("a scene outside the laws' small-strain validity (s_max/R above 0.5)", r"s_max/R"),
    ("without a material preset: diameter, density and law, a breakage force, a series' variability",
     r"without a material preset"),
    ("the camera: width_px × height_px at most 4194304 px, exposure_s at most 1/fps",
     r"px is larger than the [0-9]+ px allowed|longer than one frame period"),
    ("air: a fluid the granule can fall through (lighter than the granule; not so viscous that the fall"
     " misses the rig's flight limit or step budget)",
     r"at least as dense as the granule|settles at about .* longer than the rig's flight limit"
     r"|integration steps .* more than the .* the rig takes|did not reach the plate within the flight's time limit"),
    ("a law's unloading stiffness at least its (plastic) loading stiffness",
     r"\(the plastic loading stiffness; a softer unloading|>= loading_stiffness_n_per_m"),
    ("frames_png.frame: a frame of the film in which the granule is seen", r"is not a frame of this film"),
    ("cycles nest at most 3 deep", r"cycles are nested more than [0-9]+ deep"),
    ("a velocity whose impact energy ½mv² underflows double precision",
     r"is not a positive number in double precision"),
    ("a law's parameter the preset has no value for is required",
     r"is required for this law \(the preset has no value for it\)"),
    ("solver.method energy_quadrature: normal impacts of rate-independent laws whose energy balance"
     " has a maximum overlap", r"energy_quadrature cannot solve this scene"),
    ("breakage off with a preset: a force criterion above its breakage force (mean + 3σ)",
     r"is above the breakage force of this material"),
    ("a Walton–Braun law: unloading_stiffness_n_per_m or unloading_slope_per_m, not both",
     r"give either unloading_stiffness_n_per_m .* or unloading_slope_per_m .* not both"),
    ("a DEM export whose calibration the code's model cannot be fitted to",
     r"cannot be fitted to this calibration"),
]
# Routes whose refusals read the content of a measured curve or film (stated in the spec:
# a curve that is not a compression test, a film that is not readable or shows no granule).
# Fields whose bound the spec states in words from another field (the refusal is a
# range message at the field): prior_max_overlap_m at most the granule radius / 2.
# variability.diameter_range_m: the second at least the first.
FIELD_BOUNDS = {
    "/prior_max_overlap_m": r"is out of range: allowed \[0, ",
    "/variability/diameter_range_m/1": r"is out of range: allowed \[",
    "/camera/frames_around_impact": r"is out of range: allowed \[fit_frames = ",
}
CONTENT_ROUTES = {"/api/v1/compression/analysis", "/api/v1/drop/analysis", "/api/v1/compression/fit"}
_PATTERNS = [re.compile(p) for _, p in STATED_RULES]


def _unstated(problem):
    errors = problem.get("errors") or [{"field": "", "message": problem.get("detail", "")}]
    def stated(e):
        message = str(e.get("message", ""))
        bound = FIELD_BOUNDS.get(e.get("field"))
        return any(p.search(message) for p in _PATTERNS) or bool(bound and re.search(bound, message))

    return [e for e in errors if not stated(e)]


@schemathesis.check
@skips_on_unexpected_http_status
@requires_case_meta
def positive_data_served_or_refused_by_a_stated_rule(ctx, response, case):
    if not case.meta.generation.mode.is_positive:
        return None
    status = response.status_code
    if 200 <= status < 300 or status == 503:
        return None
    # a resource named in the path that does not exist (schemathesis's own
    # positive_data_acceptance admits 404 too)
    if status == 404 and "{" in case.operation.path:
        return None
    if status == 422:
        try:
            problem = response.json()
        except ValueError:
            problem = {"detail": response.text}
        if case.operation.path in CONTENT_ROUTES:
            return None
        unstated = _unstated(problem)
        if not unstated:
            return None
        raise AssertionError(
            "A schema-valid request was refused for a reason the spec does not state: "
            + "; ".join(f"{e.get('field')}: {e.get('message')}" for e in unstated)
        )
    raise AssertionError(f"A schema-valid request was answered {status}: {response.text[:300]}")
