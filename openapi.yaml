openapi: 3.1.0
info:
  title: "granulab"
  version: 0.1.0
  description: |
    A virtual testing machine for single granules (Antonyuk et al., Granular Matter 12
    (2010) 15–47). SI units everywhere; where a unit could be guessed wrong it is in the
    field name (`diameter_m`, `velocity_m_per_s`). Forces are compressive positive. The
    paper's effective modulus E* carries the factor 2 of Eq. (4) (`effective_modulus_paper_pa`);
    the usual Hertz modulus is `effective_modulus_usual_pa`.

    Every error is `application/problem+json` (`Problem`) with the offending fields as
    JSON pointers and messages that name the value and the allowed range; every problem
    of a request is reported at once. Bodies are JSON objects of at most 64 KiB (65536
    bytes; 413 beyond, at once from `Content-Length` or as soon as a chunked body passes
    it); trailing characters after the object are refused (400), a key given twice in
    one object is refused at its pointer (422), and an explicit `null` is refused (422):
    leave a field out to use its default. JSON is `application/json` or
    `application/*+json` (anything else, `application/jsonx` too, is 415); no
    `Content-Encoding` is decoded (`gzip`, `br`, … are 415: send the body as it is). An
    error repeats at most 80 characters of any value, name or header it quotes (and
    their length), never the input whole.

    Memory is bounded by design: a body is checked against its route's limit while it
    streams and deserialized straight into the route's request; the two upload routes
    (`/api/v1/drop/analysis`, `/api/v1/compression/analysis`) each hold a share of one
    upload budget of 512 MiB from before their body is read until the answer (a film:
    twice its body plus 96 MiB; a curve: twelve times its body plus 16 MiB); when it is
    spent an upload waits up to 2 s, then 503 `Busy` with `Retry-After`. The process's
    resident memory stays within its idle size plus 512 MiB plus 64 MiB for the small
    routes.

    Conventions a user could guess wrong: angles are in degrees, measured from the
    normal of the target (`angle_deg` in, `rebound_angle_deg` out); the default target
    is the rig's steel plate (`"steel"`, E = 210 GPa, ν = 0.25; `"rigid"` on request);
    `rebound_velocity_m_per_s` is the normal component at separation;
    `tangential_force_n` in the curve is the force on the granule along the tangential
    impact velocity (negative: it opposes it); `spin_rad_per_s` is positive in the rolling
    sense of the tangential motion.

    Every computation runs under a wall-time budget (10 s) on a pool of slots (two per
    core): a request too large for one computation is refused before computing with a 422
    that names the estimate (all of its work: pretests, series members, fits). Load is
    shed at once: when every slot is busy and the expected wait — the computations ahead
    at the pool's measured drain rate (slots ÷ the mean run time of the recent
    computations) — exceeds 1 s, or 64 already wait, the answer is 503 `Busy` within
    milliseconds, with `Retry-After` set to that expected wait (rounded up, at least 1 s);
    a queued request that has not started within 2 s gets the same answer. A computation
    whose estimate was within the limit but that ran out of wall time is 503 `Computation
    budget exceeded` (the server's limit: it is loaded); a request that asks for too much,
    or a fit that fails the same way on every retry, is 422 at the field that causes it.
    At shutdown (SIGTERM/SIGINT) running computations are cancelled and answered 503
    `Shutting down` with `Retry-After: 5`, never with partial results.

    Connections (HTTP/1.1): the request line and headers must arrive within 10 s of the
    connection waiting for them, which is also the idle keep-alive timeout (the
    connection is closed without an answer); a body must arrive within 30 s of the end of
    its headers (408 `Request timeout`, then the connection is closed). At most 512
    connections are open at once; one more is answered 503 `Busy` with `Retry-After: 1`
    and closed at once, with a line in the server's log. A URL (path and query) over 8 KiB
    is 414, headers over 32 KiB or more than 100 header lines are 431, both
    problem+json; far beyond (a URL over 64 KiB, headers over about 400 KiB or more than
    200 lines) the HTTP layer answers the bare status without a body. The binary's
    `--max-connections`, `--header-timeout-s` and `--body-timeout-s` change these limits.
    SIGTERM/SIGINT stop the server within a second: the listener closes, idle and
    half-sent connections are closed, busy ones get 0.6 s to send their answer.
servers:
  - url: http://127.0.0.1:8080
paths:
  /healthz:
    get:
      operationId: health
      summary: "Liveness"
      responses:
        "200":
          description: "The server is up."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Health" }
  /openapi.yaml:
    get:
      operationId: openapi_yaml
      summary: "This document"
      responses:
        "200":
          description: "OpenAPI 3.1 document."
          content:
            application/yaml:
              schema: { type: string }
  /openapi.json:
    get:
      operationId: openapi_json
      summary: "This document as JSON (converted from the YAML when the server starts)"
      responses:
        "200":
          description: "OpenAPI 3.1 document."
          content:
            application/json:
              schema: { type: object }
  /:
    get:
      operationId: web_page
      summary: "The web page"
      responses:
        "200":
          description: "HTML page."
          content:
            text/html:
              schema: { type: string }
  /static/{file}:
    get:
      operationId: static_file
      summary: "Files of the web page: index.html, style.css and its ES modules (app.js, the entry; api.js, fields.js, charts.js; one per tab: impact.js, compression.js, drop.js, wp.js, dem.js, repro.js)"
      parameters:
        - { name: file, in: path, required: true, description: "a file name of the page (another name is a 404)", schema: { type: string, pattern: "^[a-z]+\\.(js|css|html)$", examples: [app.js] } }
      responses:
        "200":
          description: "The file."
          content:
            text/javascript: { schema: { type: string } }
            text/css: { schema: { type: string } }
            text/html: { schema: { type: string } }
        "404":
          description: "No such file."
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
  /api/v1/materials:
    get:
      operationId: list_materials
      summary: "The material presets with values, standard deviations and sources"
      responses:
        "200":
          description: "Presets, the steel target and air."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/MaterialList" }
  /api/v1/materials/{id}:
    get:
      operationId: get_material
      summary: "One preset"
      parameters:
        - name: id
          in: path
          required: true
          schema:
            type: string
            enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6]
      responses:
        "200":
          description: "The preset."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Material" }
        "404":
          description: "Unknown id."
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
  /api/v1/models:
    get:
      operationId: list_models
      summary: "Every contact law (from the core's law table) and method with parameters, units, ranges, defaults and equation numbers"
      responses:
        "200":
          description: "The catalogue."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Models" }
  /api/v1/reproduction:
    get:
      operationId: reproduction
      summary: "The paper reproduced number by number (docs/reproduction.json)"
      description: |
        Every number of the paper granulab computes, each with the request to this API that
        computes it (method, route, body, and the JSON pointer read), the tolerance stated
        before computing, and an honest status. Generated by `cargo run --release --bin
        reproduce`; a test fails when the committed report is stale.
      responses:
        "200":
          description: "The report."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Reproduction" }
  /api/v1/reproduction/rows/{id}:
    get:
      operationId: reproduction_row
      summary: "One row of the reproduction report, computed now (the page's \"run\")"
      description: |
        Sends the row's request to this API, reads its pointer and applies the row's
        transform to the paper's quantity and unit, and judges it against the row's stated
        tolerance, exactly as `cargo run --release --bin reproduce` does.
      parameters:
        - name: id
          in: path
          required: true
          schema: { type: string, examples: ["table7-gamma-alumina-e-n"] }
      responses:
        "200":
          description: "The row."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/ReproductionRow" }
        "404": { $ref: "#/components/responses/Problem" }
  /api/v1/impact:
    post:
      operationId: impact
      summary: "One impact from the engine"
      description: |
        With `Accept: text/csv` the sampled curve (`time_s,overlap_m,force_n`, plus
        `tangential_force_n` for oblique impacts); with `Accept: image/svg+xml` a chart
        (`?chart=force_overlap`, the default, or `force_time`).
      parameters:
        - name: chart
          in: query
          required: false
          schema: { type: string, enum: [force_overlap, force_time] }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/ImpactRequest" }
      responses:
        "200":
          description: "The impact."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/ImpactResponse" }
            text/csv:
              schema: { type: string }
            image/svg+xml:
              schema: { type: string }
        "400": { $ref: "#/components/responses/Problem" }
        "406": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/work-precision:
    post:
      operationId: work_precision
      summary: "A work-precision sweep (methods × tolerances or steps) on a chart scene"
      description: "With `Accept: image/svg+xml` the chart itself; `svg: true` in the body adds it to the JSON."
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/WorkPrecisionRequest" }
      responses:
        "200":
          description: "The points of the chart."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/WorkPrecisionResponse" }
            image/svg+xml:
              schema: { type: string }
        "400": { $ref: "#/components/responses/Problem" }
        "406": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/compression:
    post:
      operationId: compression_test
      summary: "One test on the compression rig (a program of load, hold, unload, cycle and rotate steps)"
      description: |
        A punch presses one granule against a plate (two contacts in series, displacement
        the total of both, Eqs. 10–11) at the program's speeds; at 0.02 mm/s inertia is
        negligible, so every sample solves force equilibrium (stated in model_report).
        `Accept: text/csv` gives the curve (`time_s,displacement_m,force_n` and a units
        row); `Accept: image/svg+xml` a chart (`?chart=force_displacement`, the default,
        or `force_time`). Holds include creep (5 % of the elastic displacement under
        load, 5 % of the permanent deformation recovered unloaded, τ = 10 s / ln 20).
      parameters:
        - name: chart
          in: query
          required: false
          schema: { type: string, enum: [force_displacement, force_time] }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/CompressionRequest" }
      responses:
        "200":
          description: "The test."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CompressionResponse" }
            text/csv:
              schema: { type: string }
            image/svg+xml:
              schema: { type: string }
        "400": { $ref: "#/components/responses/Problem" }
        "406": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/compression/series:
    post:
      operationId: compression_series
      summary: "A series of granules on the compression rig (mean ± std of every summary value, like Table 3)"
      description: |
        Each granule is drawn from the preset's variability (diameter uniform in its range;
        yield force and displacement, or plastic stiffness, and breakage force normal with
        Table 3's means and standard deviations; seeded) and tested with the same program.
        Every per-specimen value (F_B, s_B, F_F, s_F, W_B, k_el, k_el-pl, κ_A, the contact
        diameter at breakage) has its statistic; `Accept: text/csv` gives the specimens,
        one row a granule, in SI or lab units (`units`).
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/CompressionSeriesRequest" }
      responses:
        "200":
          description: "The statistics of the series (JSON), or one row a granule (CSV: a header, a units row, then the specimens; an empty cell where a granule has no value)."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CompressionSeriesResponse" }
            text/csv:
              schema: { type: string }
        "400": { $ref: "#/components/responses/Problem" }
        "406": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/compression/analysis:
    post:
      operationId: compression_analysis
      summary: "Analysis of a compression curve (a user's own or a simulated one)"
      description: |
        Built for measured curves. The frame's stated compliance is taken out (s − C·F);
        the contact point, the force baseline, Hertz (Eq. 10) and the yield point are fitted
        together by least squares over the approach and the first loading up to 5 s_F
        (Hertz to s_F, Eq. 32 beyond with p_F of Eq. 26), so an approach segment, a zero
        shift either way and a force offset or preload start do not bias E1; p_F by Eq. 26
        and route B, k_el = 3F_F/s_F, k_el-pl from the loading samples at 0.94–1.0 of the
        largest force, κ_A; the cycles split at reversals of the displacement larger than
        10 times its noise, each with its works, e_eq, residual displacement and k_U (fits
        of the unloading); α and s_pl,1 of Eq. 57; breakage only as a fall by 50 % of the
        running peak while the punch advances. Every fitted value comes with its standard
        error (the least squares' sandwich covariance; over 50 noise seeds of curves with
        white noise the RMS of (fit − truth)/σ lies in [0.8, 1.25] for E1, F_F, s_F, k_el
        and k_U). The body is JSON (arrays or CSV text) or a raw `text/csv` body with the
        other fields as query parameters (`diameter_m`, `poisson_ratio`, `plates`,
        `frame_compliance_m_per_n`, `displacement_unit`, `force_unit`). CSV: up to 50
        metadata lines before the header (skipped and echoed in `input.metadata`), `,`,
        `;` or tab, a decimal comma with `;` or tab, columns found by name (displacement,
        deformation, position, travel, s; force, load, f) with units from the header
        (`force [kN]`, `displacement_mm`), a units row under it, or the request (m, mm,
        µm, um, nm; N, kN, mN, µN, uN). The body may be up to 8 MiB (8388608 bytes) on
        this route (one upload share: twelve times the body plus 16 MiB). Refused with 422
        at `/curve`: a curve whose force never rises 20 noise deviations above its baseline
        ("no contact found"), a Hertz part stiffer than the plates allow (E1 would be
        negative or without bound; check the units, `plates: rigid` or the frame
        compliance), and an E1 whose standard error exceeds 30 % (not resolved by the
        curve). A first loading that never leaves Hertz gives no yield point, with a warning.
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/CompressionAnalysisRequest" }
          text/csv:
            schema: { type: string, description: "the curve as a testing machine exports it (see above); the other fields as query parameters" }
      parameters:
        - { name: diameter_m, in: query, required: false, description: "with a text/csv body: granule diameter, m (required then)", schema: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 } }
        - { name: poisson_ratio, in: query, required: false, description: "with a text/csv body: ν1 (required then)", schema: { type: number, minimum: 0, maximum: 0.4999 } }
        - { name: plates, in: query, required: false, description: "with a text/csv body", schema: { type: string, enum: [steel, rigid], default: steel } }
        - { name: frame_compliance_m_per_n, in: query, required: false, description: "with a text/csv body: the frame's compliance, m/N", schema: { type: number, minimum: 0, maximum: 0.001, default: 0 } }
        - { name: displacement_unit, in: query, required: false, description: "with a text/csv body: the displacement column's unit when the CSV states none", schema: { type: string, enum: [m, mm, "µm", um, nm] } }
        - { name: force_unit, in: query, required: false, description: "with a text/csv body: the force column's unit when the CSV states none", schema: { type: string, enum: [N, kN, mN, "µN", uN] } }
      responses:
        "200":
          description: "The analysis."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CompressionAnalysis" }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/compression/fit:
    post:
      summary: "A granule's law fitted to a user's cyclic compression test"
      description: |
        Per-cycle rows (amplitude, cycles at it, the first cycle's W_L, W_el, e_eq or plastic
        displacement, any of them) and a law family; the rig runs the rows' program
        (0.02 mm/s, 200 Hz, stiff frame, hardening of the repeats by Eq. 57 when
        saturation_alpha is given) and Nelder–Mead fits the family's parameters (at most 800
        rig runs). Returns the fitted law as a `law` object ready for /impact, /drop,
        /compression and /dem-export, each parameter with its standard uncertainty
        (s²(JᵀJ)⁻¹), the model and residuals per row and the fit's quality. Families:
        power_law_plastic (power unloading: p_F, n, λ_P) and power_law_plastic_hertzian
        (Hertzian unloading: p_F, n, E*, β); neither is a law of the paper.
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/CompressionFitRequest" }
      responses:
        "200":
          description: "The fit."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/CompressionFit" }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/drop:
    post:
      operationId: drop
      summary: "One drop on the free-fall rig (fall through air, impact, rebound, filmed)"
      description: |
        A granule released at `height_m` (or arriving at `impact_velocity_m_per_s`: no fall
        is simulated) falls through air (drag with Kaskas' c_D and ½ρ_f v², buoyancy,
        added mass), hits the rig's steel plate (inclined by `target.inclination_deg` for
        oblique impacts, with the preset's friction fitted to Fig. 36) and rebounds to its
        apex, filmed by a 4000 fps camera whose frames are tracked. Restitution three ways:
        true, as the camera measures it (± its standard error), and from heights. Every
        effect is estimated first and included only where it exceeds `tolerance`
        (`model: full` includes all the rig has); `model_report` says which and why.
        `Accept: text/csv` gives the trajectory (`?table=frames`: the frame table),
        `image/svg+xml` a chart (`?chart=trajectory` with the camera's samples, or
        `?chart=restitution`).
      parameters:
        - { name: table, in: query, schema: { type: string, enum: [trajectory, frames], default: trajectory } }
        - { name: chart, in: query, schema: { type: string, enum: [trajectory, restitution], default: trajectory } }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/DropRequest" }
      responses:
        "200":
          description: "The drop."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/DropResponse" }
            text/csv:
              schema: { type: string }
            image/svg+xml:
              schema: { type: string }
        "400": { $ref: "#/components/responses/Problem" }
        "406": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/drop/series:
    post:
      operationId: drop_series
      summary: "A population of drops until enough valid rebounds (the paper's 50 per material)"
      description: |
        The drop of a mean granule plus the series' fields. Each granule's diameter is drawn
        within the fraction, its stiffness with Table 3's standard deviation, and the tilt
        of its contact normal (non-sphericity, roughness) with the preset's spread, fitted
        so that the fraction of valid rebounds (rebound angle ≤ 8°) is the paper's (80 / 30
        / 30 / 20 %). Drops until `valid_drops` are valid or `max_drops` are made (then
        `end_reason` is `max_drops` with the numbers). The camera measures each drop (it
        films the frames its fits use, without the marker: a series measures e_n and the
        rebound angle, not the spin) unless `camera` is false.
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/DropSeriesRequest" }
      responses:
        "200":
          description: "The series."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/DropSeriesResponse" }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/dem-export:
    post:
      operationId: dem_export
      summary: "A calibration exported as a LAMMPS, LIGGGHTS or Yade contact model, with a runnable check input"
      description: |
        The granule, law and target as for `/api/v1/impact` (a wall target only), plus the
        code, its model family and the velocity range of the user's simulation. granulab runs
        its impact engine on the law at each velocity (the calibration), fits the code's two
        inputs (a stiffness and a damping) so that the code's own force law — with its
        conventions for a wall's radius and mass, its damping definitions and its quirks —
        gives the calibrated restitution and contact time: by default in the least-squares
        sense over every velocity of the range (the relative errors of e and t_c at each
        velocity, all weighted equally; the order of the list does not matter), or with
        `fit: check_velocity` exactly at the check velocity (default the slowest), and
        answers the code's parameters in its names, a complete input that prints
        `granulab_check e=<value> tc=<value>`, the step to use, what the code will compute at
        every velocity (`predicted`), the mismatch between the code's model and granulab's law,
        each convention with its size, and a warning for each above 1e-3. Verified by running
        Debian's lammps 20220106, liggghts 3.8.0 and yade 2023.02a (tests/dem_codes.rs).
        Models: lammps `hertz_tsuji`, `hertz_viscoelastic`, `hooke`; liggghts `hertz`, `hooke`, `thornton_ning`, `hooke_hysteresis`;
        yade `viscoelastic`, `hertz_mindlin`. LIGGGHTS `edinburgh` (the code that runs the
        power-law-plastic law's family) is refused with a 422 at /model: its inputs are not
        checked against the code; the power-law-plastic law itself is exported to every model
        above, fitted to its impacts. A fit that cannot reach its target is a 422 naming the
        cause (measured_restitution, law, diameter_m or material) and its value.
        `contacts` (default both): `wall` at the top level, `particle` under `particle`,
        each with its own fitted inputs, since the codes' pair styles read the same inputs
        differently (LAMMPS pair_style granular writes E/(2(1−ν²)), R/2, m/2 where its
        wall writes E/(2(1−ν)), R, m; Yade's ViscElMat realises about tc and en
        sphere–sphere but √2·tc against a wall). The particle calibration is granulab's
        granule-on-granule impact of two identical granules at the relative approach speed;
        each code's pair check input (two granules head-on) is run in CI.
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/DemExportRequest" }
      responses:
        "200":
          description: "The export."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/DemExportResponse" }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/drop/sweep:
    post:
      operationId: drop_sweep
      summary: "One drop swept over impact speeds (Fig. 31) or impact angles (Figs. 36–37)"
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/DropSweepRequest" }
      responses:
        "200":
          description: "The sweep."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/DropSweepResponse" }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/drop/frames:
    post:
      operationId: drop_frames
      summary: "The camera's frames of a drop as PNG (one frame, or a contact sheet around the impact)"
      description: |
        The drop request plus `frames_png`: `frame` (a frame number of the frame table) for
        that whole frame, else a contact sheet of the `around_impact` frames on each side of
        the contact, each a `tile_px` square crop around the impact point. The same request
        gives the same bytes.
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/DropFramesRequest" }
      responses:
        "200":
          description: "8-bit grayscale PNG."
          content:
            image/png:
              schema: { type: string, contentMediaType: image/png }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
  /api/v1/drop/analysis:
    post:
      operationId: drop_analysis
      summary: "A user's own film measured like the simulated ones (frames as PNG, a ZIP, or a frame table)"
      description: |
        `multipart/form-data` with the settings as text fields (`fps`, `pixel_size_m`,
        optional `inclination_deg`, `plate_row_px`, `diameter_m`, `fit_frames`,
        `gravity_m_per_s2`, and as JSON arrays `frame_index`, `frame_times_s`, `roi_px`,
        `masks_px`) and the film as PNG files in `frame` parts (in order), `frames_zip`
        parts (PNGs in the order of the frame numbers in their names, else of their names)
        or a `frame_table` CSV part (`frame,x_px,y_px`, an optional units row); or
        `application/json` with the settings and `frames` [{frame, x_px, y_px}]. PNGs are
        read at their bit depth (8, or 16 holding 10–16 bits). The background is the
        per-pixel median of up to 15 frames spread over the film; a pixel is the granule's
        when it is brighter than the background by 5 times the sensor noise (at least 3
        levels); the region of interest, the user's rectangles and the pixels below
        `plate_row_px` are left out; the granule is the region of its size nearest the
        predicted track, and a frame without one is counted with its reason. Frame times
        come from `frame_times_s`, `frame_index`, the numbers in the file names or the
        order of upload; missing frames are reported. Quadratic fits over `fit_frames`
        frames on each side are evaluated where the granule's lowest point meets the plate
        row (a horizontal plate with `plate_row_px`), else where they meet, said so in
        `evaluated`; the fitted gravity and the tracked diameter are compared with the
        stated settings and a disagreement is a warning with the implied fps or pixel size.
        Every frame must be of the first frame's size. Limits: multipart bodies up to 64 MiB
        (67108864 bytes), JSON bodies up to 1 MiB (1048576 bytes); a setting at most 256
        bytes (`frame_index`, `frame_times_s`, `masks_px` at most 131072) and given once; one `frame_table` of at most 1 MiB; `frame` parts and any
        number of `frames_zip` parts (taken in order) with at most 4000 frames of at most
        4194304 px each; per request (over all parts) at most 268435456 decoded pixels
        and 256 MiB unzipped, one ZIP entry at most 32 MiB, a ZIP at most 8000 entries.
        The frames are unzipped, decoded and tracked one at a time in the computation
        pool under the request's 10 s budget (422 when it runs out), so one request's
        peak memory is at most twice its body plus 96 MiB; it holds that share of the
        512 MiB upload budget (see the API's description; 503 `Busy` when spent).
      requestBody:
        required: true
        content:
          multipart/form-data:
            schema:
              type: object
              additionalProperties: false
              required: [fps, pixel_size_m]
              description: "the film once: PNG frame parts, one frames_zip or one frame_table"
              examples:
                - { fps: 4000, pixel_size_m: 6.0e-05, frame_table: "frame,x_px,y_px\n0,100.0,77.0417\n1,100.0,83.0926\n2,100.0,89.1537\n3,100.0,95.2251\n4,100.0,101.3067\n5,100.0,107.3984\n6,100.0,113.5004\n7,100.0,119.6126\n8,100.0,125.735\n9,100.0,131.8676\n10,100.0,138.0104\n11,100.0,144.1634\n12,100.0,150.3267\n13,100.0,156.5001\n14,100.0,162.6838\n15,100.0,168.8776\n16,100.0,175.0817\n17,100.0,181.2959\n18,100.0,187.5204\n19,100.0,193.7551\n20,100.0,200.0\n21,100.0,195.6301\n22,100.0,191.2704\n23,100.0,186.9209\n24,100.0,182.5817\n25,100.0,178.2526\n26,100.0,173.9338\n27,100.0,169.6251\n28,100.0,165.3267\n29,100.0,161.0384\n30,100.0,156.7604\n31,100.0,152.4926\n32,100.0,148.235\n33,100.0,143.9876\n34,100.0,139.7504\n35,100.0,135.5234\n36,100.0,131.3067\n37,100.0,127.1001\n38,100.0,122.9038\n39,100.0,118.7176\n" }
              allOf:
                - if: { required: [frame] }
                  then: { not: { anyOf: [{ required: [frames_zip] }, { required: [frame_table] }] } }
                  else:
                    if: { required: [frames_zip] }
                    then: { not: { required: [frame_table] } }
                    else: { required: [frame_table] }
              properties:
                fps: { type: number, minimum: 1, maximum: 1.0e+7 }
                pixel_size_m: { type: number, minimum: 1.0e-9, maximum: 1 }
                inclination_deg: { type: number, minimum: 0, maximum: 80, default: 0 }
                plate_row_px: { type: number, minimum: -1000000, maximum: 1000000 }
                diameter_m: { type: number, minimum: 1.0e-7, maximum: 1 }
                fit_frames: { type: integer, minimum: 4, maximum: 200, default: 10 }
                frame_index: { type: array, items: { type: integer, minimum: 0 }, description: "frame number of each frame in order (increasing); overrides the file names' numbers" }
                frame_times_s: { type: array, items: { type: number }, description: "time of each frame in order (increasing), s" }
                roi_px: { type: array, items: { type: integer, minimum: 0, maximum: 65535 }, minItems: 4, maxItems: 4, description: "region of interest [x0, y0, x1, y1], px" }
                masks_px: { type: array, items: { type: array, items: { type: integer, minimum: 0, maximum: 65535 }, minItems: 4, maxItems: 4 }, description: "rectangles [x0, y0, x1, y1] left out of the tracking, px" }
                gravity_m_per_s2: { type: number, minimum: 0.1, maximum: 1000, default: 9.80665 }
                frame: { type: array, minItems: 1, maxItems: 4000, items: { type: string, contentMediaType: image/png } }
                frames_zip: { type: string, contentMediaType: application/zip }
                frame_table: { type: string, contentMediaType: text/csv }
          application/json:
            schema: { $ref: "#/components/schemas/FilmTableRequest" }
      responses:
        "200":
          description: "The tracked frames and the measurement."
          content:
            application/json:
              schema: { $ref: "#/components/schemas/FilmAnalysis" }
        "400": { $ref: "#/components/responses/Problem" }
        "413": { $ref: "#/components/responses/Problem" }
        "415": { $ref: "#/components/responses/Problem" }
        "422": { $ref: "#/components/responses/Problem" }
        "503": { $ref: "#/components/responses/Problem" }
components:
  responses:
    Problem:
      description: |
        The request was refused; the body names the fields. Beyond its schema, a request is
        refused (422) by the rules that compare values with each other, with the
        computation's budget or with the content of a measured curve or film:
        a request too large for one computation (the estimate is named; the work
        precision sweep takes at most 5e6 fixed steps); max_drops below valid_drops; a
        scene outside the laws' small-strain validity (s_max/R above 0.5); a curve whose
        arrays differ in length, or whose content is not a compression test (too few
        samples, no Hertz part); a film that is not a readable PNG, ZIP or frame table, or
        shows no granule to track over enough frames; cyclic rows of a fit that no law of
        the family can run. An elastic target with diameter_m needs density_kg_m3 and the
        reverse (together they make it a granule); s_pl,1 lies below half the granule's
        diameter; unloading_stiffness_n_per_m applies to linear unloading only; a program
        executes at most 20000 steps with its cycles expanded. A preset's law whose
        Young's modulus is derived from its yield point (route B) needs a target stiff
        enough for that modulus to come out positive. A Walton–Braun law takes
        unloading_stiffness_n_per_m or unloading_slope_per_m, not both. A camera's
        frames_around_impact is at least its fit_frames. A DEM export whose calibration
        the code's model cannot be fitted to (e.g. hooke against a restitution of 1 at the
        slowest velocity) is refused at the law or measured_restitution, with the reason.
        Without a material preset a granule needs its diameter, density and law, and what
        the preset would give: a breakage force for breakage, the variability of a series,
        and every parameter of its law the preset has no value for.
      content:
        application/problem+json:
          schema: { $ref: "#/components/schemas/Problem" }
  schemas:
    Reproduction:
      type: object
      required: [title, generated_by, summary, statuses, rows]
      properties:
        title: { type: string }
        generated_by: { type: string }
        summary:
          type: object
          required: [rows, predictions, by_class]
          description: "The headline counts predictions only; by_class counts every class × status."
          properties:
            rows: { type: integer }
            predictions: { type: object, additionalProperties: { type: integer } }
            by_class: { type: object, additionalProperties: { type: object, additionalProperties: { type: integer } } }
        statuses: { type: object, additionalProperties: { type: integer } }
        rows:
          type: array
          items: { $ref: "#/components/schemas/ReproductionRow" }
    ReproductionRow:
      type: object
      required: [id, section, source, quantity, unit, paper, granulab, relative_difference, tolerance, class, status, note, figure, request]
      properties:
        id: { type: string }
        section: { type: string }
        source: { type: string, description: "Table 3, Eq. 17, Fig. 14, …" }
        quantity: { type: string }
        unit: { type: string }
        paper: { type: number, description: "as printed" }
        granulab: { type: number }
        relative_difference: { type: number }
        tolerance: { type: number, description: "stated before computing: the paper's printed precision or its ±" }
        class: { type: string, enum: [prediction, calibration, identity, paper_check] }
        status: { type: string, enum: [reproduced, not_reproduced, not_reproducible, paper_inconsistent] }
        note: { type: string }
        figure: { type: [string, "null"], description: "an SVG of docs/figures/ drawn for this row" }
        request:
          type: object
          required: [method, route, pointer]
          properties:
            method: { type: string, enum: [GET, POST] }
            route: { type: string }
            body: {}
            pointer: { type: string }
    Camera:
      type: object
      additionalProperties: false
      properties:
        fps: { type: number, minimum: 1, maximum: 1000000, default: 4000 }
        width_px: { type: integer, minimum: 16, maximum: 65536, default: 512 }
        height_px: { type: integer, minimum: 16, maximum: 65536, default: 256, description: "width_px × height_px at most 4194304 px" }
        pixel_size_m: { type: number, minimum: 1.0e-7, maximum: 0.01, default: 6.0e-5 }
        field_of_view:
          type: object
          additionalProperties: false
          description: "where the impact point is in the frame (default the middle column, 85 % of the height)"
          properties:
            target_column_px: { type: number, minimum: 0 }
            target_row_px: { type: number, minimum: 0 }
        exposure_s: { type: number, minimum: 0, maximum: 1, description: "at most 1/fps; motion blur v·t_exp (default: 1e-5 s, or one frame period 1/fps when that is shorter)" }
        noise: { type: number, minimum: 0, maximum: 50, default: 2, description: "sensor noise, grey levels (of 255)" }
        seed: { type: integer, minimum: 0, maximum: 18446744073709551615, default: 1, description: "a whole number 0 to 2^64 − 1" }
        marker: { type: boolean, default: true, description: "a darker spot on the granule to measure its rotation (Fig. 35)" }
        fit_frames: { type: integer, minimum: 4, maximum: 1000, description: "frames per fit on each side of the impact (default: 2.5 ms of flight, 10 frames at 4000 fps, at least 8)" }
        frames_around_impact: { type: integer, minimum: 4, maximum: 2500, description: "film only this many frames on each side of the impact, at least fit_frames (default: every frame in the field of view)" }
    DropRequest:
      examples:
        - { material: "gamma_alumina", height_m: 0.3 }
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, density_kg_m3, law] }
        - if: { required: [height_m] }
          then: { not: { required: [impact_velocity_m_per_s] } }
      type: object
      additionalProperties: false
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id (its d50, ρ, drop-rig law, fitted friction and variability)" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        height_m: { type: number, minimum: 0.001, maximum: 100, description: "release height of the granule's lowest point above the plate, at least 1 mm (below it the air cushion between granule and plate and the granule's own size govern the approach, and the camera sees no fall to fit; default 0.1 m)" }
        impact_velocity_m_per_s: { type: number, minimum: 0.01, maximum: 100, description: "instead of height_m: no fall is simulated; at least 1 cm/s (slower approaches are governed by the air cushion and adhesion, which the rig does not model)" }
        air:
          description: '"air" (default: the library''s, 1.19 kg/m³, 1.8e-5 Pa s), "vacuum", or a fluid of your own. The granule must be able to fall through it: a fluid at least as dense as the granule (it floats), or one so viscous that the granule would not reach the plate within the rig''s flight limit (Stokes settling, the limit 20·√(2(h + d)/g) + 1 s) or would need more than 30000 flight steps (the Stokes relaxation time (ρ1 + ½ρ_f)d²/(18η) against the fall time), is refused at this fluid''s field; with the library''s air such a granule (below about 10 µm) is refused at the field you sent (diameter_m, density_kg_m3 or height_m)'
          oneOf:
            - { type: string, enum: [air, vacuum] }
            - type: object
              additionalProperties: false
              required: [density_kg_m3, viscosity_pa_s]
              properties:
                density_kg_m3: { type: number, minimum: 0.001, maximum: 2000, description: "kg/m³, from a rough vacuum (about 1 mbar; below it use \"vacuum\") and below the granule's density" }
                viscosity_pa_s: { type: number, minimum: 1.0e-6, maximum: 10, description: "Pa·s, from below any gas (hydrogen 8.8e-6) to beyond glycerol" }
        gravity_m_per_s2: { type: number, minimum: 0.1, maximum: 1000, default: 9.81, description: "a free fall needs gravity: at least 0.1 m/s²" }
        target:
          oneOf:
            - { type: string, enum: [steel, rigid] }
            - type: object
              additionalProperties: false
              properties:
                type:
                  default: steel
                  oneOf:
                    - { type: string, enum: [steel, rigid] }
                    - type: object
                      additionalProperties: false
                      required: [youngs_modulus_pa, poisson_ratio, density_kg_m3]
                      properties:
                        youngs_modulus_pa: { type: number, minimum: 1.0e+6, maximum: 1.0e+13, description: "a plate from rubber (about 1e6 Pa) to the stiffest solids" }
                        poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
                        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
                inclination_deg: { type: number, minimum: 0, maximum: 80, default: 0, description: "the impact angle from the plate normal of a vertical fall" }
                thickness_m: { type: number, minimum: 0.0001, maximum: 10, default: 0.03 }
                width_m: { type: number, minimum: 0.001, maximum: 100, default: 0.21 }
        tangential:
          type: object
          additionalProperties: false
          required: [friction_coefficient]
          description: "default: the preset's μ fitted to Fig. 36; frictionless without a preset"
          properties:
            friction_coefficient: { type: number, minimum: 0, maximum: 2 }
            stiffness_ratio: { type: number, exclusiveMinimum: 0, maximum: 10 }
        camera:
          description: "the camera films every drop unless false; defaults from the paper (4000 fps, 512 × 256 px)"
          oneOf:
            - { type: boolean }
            - $ref: "#/components/schemas/Camera"
        tolerance: { type: number, exclusiveMinimum: 0, maximum: 1, default: 0.001, description: "an effect is included where its estimated relative size exceeds this" }
        model: { type: string, enum: [reduced, full], default: reduced }
        solver:
          type: object
          additionalProperties: false
          properties:
            method: { type: string, enum: [auto, energy_quadrature, dopri5, dop853], default: auto, description: "energy_quadrature solves the contact from its energy balance: only normal impacts (no inclination, spin or tangential friction) of rate-independent laws with a closed-form loading work, whose loading work reaches the impact energy and whose force at the maximum overlap exceeds the weight; other scenes are refused at solver/method (\"energy_quadrature cannot solve this scene\", with the reason): use auto" }
            rtol: { type: number, minimum: 1.0e-14, maximum: 0.1, default: 1.0e-8 }
        trajectory_points: { type: integer, minimum: 0, maximum: 10000, default: 200 }
        frames: { type: boolean, default: true, description: "include the frame table" }
        svg: { type: boolean, default: false, description: "add both charts (trajectory, restitution) to the JSON" }
    DropSeriesRequest:
      examples:
        - { material: "gamma_alumina", height_m: 0.3, valid_drops: 50 }
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, density_kg_m3, law] }
        - if: { required: [height_m] }
          then: { not: { required: [impact_velocity_m_per_s] } }
      type: object
      additionalProperties: false
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id (its d50, ρ, drop-rig law, fitted friction and variability)" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        height_m: { type: number, minimum: 0.001, maximum: 100, description: "release height of the granule's lowest point above the plate, at least 1 mm (below it the air cushion between granule and plate and the granule's own size govern the approach, and the camera sees no fall to fit; default 0.1 m)" }
        impact_velocity_m_per_s: { type: number, minimum: 0.01, maximum: 100, description: "instead of height_m: no fall is simulated; at least 1 cm/s (slower approaches are governed by the air cushion and adhesion, which the rig does not model)" }
        air:
          description: '"air" (default: the library''s, 1.19 kg/m³, 1.8e-5 Pa s), "vacuum", or a fluid of your own. The granule must be able to fall through it: a fluid at least as dense as the granule (it floats), or one so viscous that the granule would not reach the plate within the rig''s flight limit (Stokes settling, the limit 20·√(2(h + d)/g) + 1 s) or would need more than 30000 flight steps (the Stokes relaxation time (ρ1 + ½ρ_f)d²/(18η) against the fall time), is refused at this fluid''s field; with the library''s air such a granule (below about 10 µm) is refused at the field you sent (diameter_m, density_kg_m3 or height_m)'
          oneOf:
            - { type: string, enum: [air, vacuum] }
            - type: object
              additionalProperties: false
              required: [density_kg_m3, viscosity_pa_s]
              properties:
                density_kg_m3: { type: number, minimum: 0.001, maximum: 2000, description: "kg/m³, from a rough vacuum (about 1 mbar; below it use \"vacuum\") and below the granule's density" }
                viscosity_pa_s: { type: number, minimum: 1.0e-6, maximum: 10, description: "Pa·s, from below any gas (hydrogen 8.8e-6) to beyond glycerol" }
        gravity_m_per_s2: { type: number, minimum: 0.1, maximum: 1000, default: 9.81, description: "a free fall needs gravity: at least 0.1 m/s²" }
        target:
          oneOf:
            - { type: string, enum: [steel, rigid] }
            - type: object
              additionalProperties: false
              properties:
                type:
                  default: steel
                  oneOf:
                    - { type: string, enum: [steel, rigid] }
                    - type: object
                      additionalProperties: false
                      required: [youngs_modulus_pa, poisson_ratio, density_kg_m3]
                      properties:
                        youngs_modulus_pa: { type: number, minimum: 1.0e+6, maximum: 1.0e+13, description: "a plate from rubber (about 1e6 Pa) to the stiffest solids" }
                        poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
                        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
                inclination_deg: { type: number, minimum: 0, maximum: 80, default: 0, description: "the impact angle from the plate normal of a vertical fall" }
                thickness_m: { type: number, minimum: 0.0001, maximum: 10, default: 0.03 }
                width_m: { type: number, minimum: 0.001, maximum: 100, default: 0.21 }
        tangential:
          type: object
          additionalProperties: false
          required: [friction_coefficient]
          description: "default: the preset's μ fitted to Fig. 36; frictionless without a preset"
          properties:
            friction_coefficient: { type: number, minimum: 0, maximum: 2 }
            stiffness_ratio: { type: number, exclusiveMinimum: 0, maximum: 10 }
        camera:
          description: "the camera films every drop unless false; defaults from the paper (4000 fps, 512 × 256 px)"
          oneOf:
            - { type: boolean }
            - $ref: "#/components/schemas/Camera"
        tolerance: { type: number, exclusiveMinimum: 0, maximum: 1, default: 0.001, description: "an effect is included where its estimated relative size exceeds this" }
        model: { type: string, enum: [reduced, full], default: reduced }
        solver:
          type: object
          additionalProperties: false
          properties:
            method: { type: string, enum: [auto, energy_quadrature, dopri5, dop853], default: auto, description: "energy_quadrature solves the contact from its energy balance: only normal impacts (no inclination, spin or tangential friction) of rate-independent laws with a closed-form loading work, whose loading work reaches the impact energy and whose force at the maximum overlap exceeds the weight; other scenes are refused at solver/method (\"energy_quadrature cannot solve this scene\", with the reason): use auto" }
            rtol: { type: number, minimum: 1.0e-14, maximum: 0.1, default: 1.0e-8 }
        valid_drops: { type: integer, minimum: 1, maximum: 5000, default: 50 }
        max_drops: { type: integer, minimum: 1, maximum: 5000, description: "default 20 × valid_drops (at most 5000); at least valid_drops" }
        seed: { type: integer, minimum: 0, maximum: 18446744073709551615, default: 1, description: "a whole number 0 to 2^64 − 1" }
        max_rebound_angle_deg: { type: number, exclusiveMinimum: 0, maximum: 90, default: 8 }
        include_drops: { type: boolean, default: false }
        variability:
          type: object
          additionalProperties: false
          properties:
            diameter_range_m: { type: array, items: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }, minItems: 2, maxItems: 2, description: "smallest and largest diameter, m: the second at least the first" }
            stiffness_std: { type: number, minimum: 0, maximum: 1 }
            tilt_std_deg: { type: number, minimum: 0, maximum: 45 }
            restitution_std: { type: number, minimum: 0, maximum: 0.5, description: "relative spread of a Walton–Braun granule's e (default: Table 7's std over its mean)" }
    DemExportRequest:
      examples:
        - { material: "gamma_alumina", law: { type: "elastic_plastic" }, code: "yade", model: "hertz_mindlin", velocities_m_per_s: [4, 1, 2, 3, 5] }
      type: object
      additionalProperties: false
      required: [code, model, velocities_m_per_s]
      description: "the model must be one of its code's (see model)"
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, density_kg_m3, law] }
        - if: { properties: { code: { const: lammps } } }
          then: { properties: { model: { enum: [hertz_tsuji, hertz_viscoelastic, hooke] } } }
        - if: { properties: { code: { const: liggghts } } }
          then: { properties: { model: { enum: [hertz, hooke, thornton_ning, hooke_hysteresis] } } }
        - if: { properties: { code: { const: yade } } }
          then: { properties: { model: { enum: [viscoelastic, hertz_mindlin] } } }
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id (its d50, ρ, drop-rig law and assumed ν1)" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 10 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        target: { $ref: "#/components/schemas/WallTarget" }
        code: { type: string, enum: [lammps, liggghts, yade] }
        model: { type: string, enum: [hertz_tsuji, hertz_viscoelastic, hooke, hertz, thornton_ning, hooke_hysteresis, viscoelastic, hertz_mindlin], description: "lammps: hertz_tsuji, hertz_viscoelastic, hooke; liggghts: hertz, hooke, thornton_ning, hooke_hysteresis; yade: viscoelastic, hertz_mindlin" }
        velocities_m_per_s:
          type: array
          minItems: 1
          maxItems: 50
          items: { type: number, minimum: 0.001, maximum: 100 }
          description: "the velocity range of the user's simulation, m/s, each 1 mm/s to 100 m/s (slower contacts are resting ones, not impacts); the inputs are fitted over all of them (fit: range) in any order"
        check_velocity_m_per_s: { type: number, minimum: 0.001, maximum: 100, description: "the check input's velocity, one of velocities_m_per_s (default: the slowest); with fit: check_velocity the inputs are fitted exactly there" }
        fit: { type: string, enum: [range, check_velocity], default: range, description: "range: least squares of the relative errors of e and t_c at every velocity, all weighted equally; check_velocity: exact at the check velocity" }
        poisson_ratio: { type: number, minimum: 0, maximum: 0.4999, description: "ν1 for the codes' Hertz models (default: the preset's assumed ν1, else 0.25)" }
        measured_restitution: { type: number, exclusiveMinimum: 0, maximum: 1, description: "a restitution measured on the free-fall rig (the drop analysis's e_n), used at every velocity instead of the law's; the law still gives contact time and peak force" }
        svg: { type: boolean, default: false, description: "add the restitution-against-velocity chart of granulab's law and the code's model as chart_svg" }
        contacts:
          type: array
          minItems: 1
          maxItems: 2
          uniqueItems: true
          items: { type: string, enum: [wall, particle] }
          default: [wall, particle]
          description: "wall: the granule against the wall (fix wall/gran, utils.wall), at the top level of the response; particle: two identical granules (LAMMPS pair_style granular, LIGGGHTS pair_style gran, Yade sphere–sphere) calibrated on granulab's granule-on-granule impact at the relative approach speed and fitted with its own inputs, under particle. Each is listed once"
    DemPoint:
      type: object
      additionalProperties: false
      required: [velocity_m_per_s, restitution, contact_time_s, max_force_n]
      properties:
        velocity_m_per_s: { type: number }
        restitution: { type: number }
        contact_time_s: { type: number }
        max_force_n: { type: number }
    DemExportResponse:
      type: object
      additionalProperties: false
      required: [code, code_version, model, model_description, stiffness_note, calibration, fit, contacts]
      description: "the granule–wall export (contacts has wall) at the top level: its fields are those of DemContactExport; the granule–granule export under particle (contacts has particle)"
      properties:
        code: { type: string }
        code_version: { type: string, description: "the version whose behaviour granulab models (and CI runs)" }
        model: { type: string }
        model_description: { type: string }
        stiffness_note: { type: string, description: "one line on why the exported stiffness input (E, k_n or tc) is not the granule's own modulus" }
        fit:
          type: object
          additionalProperties: false
          required: [mode, weights, check_velocity_m_per_s, iterations]
          properties:
            mode: { type: string, enum: [range, check_velocity] }
            weights: { type: string }
            check_velocity_m_per_s: { type: number }
            iterations: { type: integer }
        calibration:
          type: object
          additionalProperties: false
          required: [source, law, target, diameter_m, density_kg_m3, mass_kg, poisson_ratio, poisson_ratio_source, restitution_source, particle_partner, model_report]
          properties:
            source: { type: string }
            law: { type: object, description: "granulab's law with its effective constants" }
            target: { type: string }
            diameter_m: { type: number }
            density_kg_m3: { type: number }
            mass_kg: { type: number }
            poisson_ratio: { type: number }
            poisson_ratio_source: { type: string }
            restitution_source: { type: string }
            particle_partner: { type: string, description: "the second granule of the granule–granule calibration" }
            model_report: { $ref: "#/components/schemas/ModelReport" }
        contacts: { type: array, items: { type: string, enum: [wall, particle] }, description: "the contacts exported, in the request's order" }
        particle: { $ref: "#/components/schemas/DemContactExport" }
        parameters: { $ref: "#/components/schemas/DemParameters" }
        input: { type: string, description: "a complete input for one granule hitting the wall (particle: two granules colliding head-on at the relative speed) at the check velocity; prints granulab_check e=<value> tc=<value>, tc the duration of the contact force on granule 1 (the steps with a force times the step)" }
        check: { $ref: "#/components/schemas/DemCheck" }
        timestep_s: { type: number, description: "the step to use in production: the shortest contact time of the range / 50, at most the stability limit over minimum_stability_margin (5)" }
        timestep: { $ref: "#/components/schemas/DemTimestep" }
        predicted:
          type: array
          description: "what the code will compute with the exported inputs at each velocity of the range, in the request's order"
          items: { $ref: "#/components/schemas/DemPoint" }
        mismatch: { $ref: "#/components/schemas/DemMismatch" }
        conventions: { $ref: "#/components/schemas/DemConventions" }
        warnings: { type: array, items: { type: string }, description: "every convention above 1e-3, the mismatch across the range, a step error above 1e-3" }
        fit_iterations: { type: integer }
        chart_svg: { type: string, description: "with svg: true" }
    DemContactExport:
      type: object
      additionalProperties: false
      required: [parameters, input, check, timestep_s, timestep, predicted, mismatch, conventions, warnings, fit_iterations]
      description: "one contact's export: the code's inputs, its check input, the step and what the code will compute"
      properties:
        parameters: { $ref: "#/components/schemas/DemParameters" }
        input: { type: string, description: "a complete input for one granule hitting the wall (particle: two granules colliding head-on at the relative speed) at the check velocity; prints granulab_check e=<value> tc=<value>, tc the duration of the contact force on granule 1 (the steps with a force times the step)" }
        check: { $ref: "#/components/schemas/DemCheck" }
        timestep_s: { type: number, description: "the step to use in production: the shortest contact time of the range / 50, at most the stability limit over minimum_stability_margin (5)" }
        timestep: { $ref: "#/components/schemas/DemTimestep" }
        predicted:
          type: array
          description: "what the code will compute with the exported inputs at each velocity of the range, in the request's order"
          items: { $ref: "#/components/schemas/DemPoint" }
        mismatch: { $ref: "#/components/schemas/DemMismatch" }
        conventions: { $ref: "#/components/schemas/DemConventions" }
        warnings: { type: array, items: { type: string }, description: "every convention above 1e-3, the mismatch across the range, a step error above 1e-3" }
        fit_iterations: { type: integer }
        chart_svg: { type: string, description: "with svg: true" }
    DemParameters:
      type: array
      description: "the code's inputs in its own names and SI units"
      items:
        type: object
        additionalProperties: false
        required: [name, value, unit, meaning]
        properties:
          name: { type: string }
          value: { type: number }
          unit: { type: string }
          meaning: { type: string }
    DemCheck:
      type: object
      additionalProperties: false
      required: [velocity_m_per_s, timestep_s, steps, file_name, command, prints]
      properties:
        velocity_m_per_s: { type: number }
        timestep_s: { type: number, description: "the check input's step (contact time / 10000)" }
        steps: { type: integer }
        file_name: { type: string }
        command: { type: string }
        prints: { type: string }
    DemTimestep:
      type: object
      additionalProperties: false
      required: [timestep_s, critical_timestep_s, stability_margin, restitution_error_at_timestep, contact_time_error_at_timestep, restitution_error_order, contact_time_error_order, limited_by_stability, minimum_stability_margin, coarser, basis]
      properties:
        timestep_s: { type: number }
        critical_timestep_s: { type: number, description: "velocity Verlet's stability limit 2/ω at the stiffest point of the range" }
        stability_margin: { type: number, description: "critical_timestep_s / timestep_s, at least minimum_stability_margin" }
        restitution_error_at_timestep: { type: number, description: "relative, signed: velocity Verlet on the code's force law at the check velocity against the accurate collision" }
        contact_time_error_at_timestep: { type: number, description: "relative, signed; the contact time counted in steps, as the check input counts it" }
        restitution_error_order: { type: [number, "null"], description: "p of err ∝ dt^p: the slope of ln|err| against ln dt over the coarser rows with a stability margin above 2 (null with fewer than two rows above 1e-9)" }
        contact_time_error_order: { type: [number, "null"] }
        limited_by_stability: { type: boolean, description: "the stability limit, not the contact time / 50, set the step" }
        minimum_stability_margin: { type: number }
        coarser:
          type: array
          description: "the errors at 1, 2, 5 and 10 times the recommended step"
          items:
            type: object
            additionalProperties: false
            required: [multiple, timestep_s, stability_margin, restitution_error, contact_time_error]
            properties:
              multiple: { type: number }
              timestep_s: { type: number }
              stability_margin: { type: number, description: "below 1 the step is unstable" }
              restitution_error: { type: [number, "null"], description: "null: the stepped impact did not end" }
              contact_time_error: { type: [number, "null"] }
        basis: { type: string }
    DemMismatch:
      type: array
      description: "the code's model against granulab's law at each velocity"
      items:
        type: object
        additionalProperties: false
        required: [velocity_m_per_s, granulab, code, restitution_relative_difference, contact_time_relative_difference, max_force_relative_difference]
        properties:
          velocity_m_per_s: { type: number }
          granulab: { $ref: "#/components/schemas/DemPoint" }
          code: { $ref: "#/components/schemas/DemPoint" }
          restitution_relative_difference: { type: number }
          contact_time_relative_difference: { type: number }
          max_force_relative_difference: { type: number }
    DemConventions:
      type: array
      description: "each convention of the code that changes a number, with its relative size for this export (the code's value over the textbook reading's, minus 1)"
      items:
        type: object
        additionalProperties: false
        required: [name, description, relative_size, compensated]
        properties:
          name: { type: string }
          description: { type: string }
          relative_size: { type: number }
          compensated: { type: boolean, description: "whether the exported inputs already make up for it" }
    DropSweepRequest:
      examples:
        - { material: "gamma_alumina", camera: false, sweep: { angles_deg: [0, 20, 40, 60] } }
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, density_kg_m3, law] }
        - if: { required: [height_m] }
          then: { not: { required: [impact_velocity_m_per_s] } }
        - if: { required: [sweep], properties: { sweep: { required: [velocities_m_per_s] } } }
          then: { not: { required: [height_m] } }
      type: object
      additionalProperties: false
      required: [sweep]
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id (its d50, ρ, drop-rig law, fitted friction and variability)" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        height_m: { type: number, minimum: 0.001, maximum: 100, description: "release height of the granule's lowest point above the plate, at least 1 mm (below it the air cushion between granule and plate and the granule's own size govern the approach, and the camera sees no fall to fit; default 0.1 m)" }
        impact_velocity_m_per_s: { type: number, minimum: 0.01, maximum: 100, description: "instead of height_m: no fall is simulated; at least 1 cm/s (slower approaches are governed by the air cushion and adhesion, which the rig does not model)" }
        air:
          description: '"air" (default: the library''s, 1.19 kg/m³, 1.8e-5 Pa s), "vacuum", or a fluid of your own. The granule must be able to fall through it: a fluid at least as dense as the granule (it floats), or one so viscous that the granule would not reach the plate within the rig''s flight limit (Stokes settling, the limit 20·√(2(h + d)/g) + 1 s) or would need more than 30000 flight steps (the Stokes relaxation time (ρ1 + ½ρ_f)d²/(18η) against the fall time), is refused at this fluid''s field; with the library''s air such a granule (below about 10 µm) is refused at the field you sent (diameter_m, density_kg_m3 or height_m)'
          oneOf:
            - { type: string, enum: [air, vacuum] }
            - type: object
              additionalProperties: false
              required: [density_kg_m3, viscosity_pa_s]
              properties:
                density_kg_m3: { type: number, minimum: 0.001, maximum: 2000, description: "kg/m³, from a rough vacuum (about 1 mbar; below it use \"vacuum\") and below the granule's density" }
                viscosity_pa_s: { type: number, minimum: 1.0e-6, maximum: 10, description: "Pa·s, from below any gas (hydrogen 8.8e-6) to beyond glycerol" }
        gravity_m_per_s2: { type: number, minimum: 0.1, maximum: 1000, default: 9.81, description: "a free fall needs gravity: at least 0.1 m/s²" }
        target:
          oneOf:
            - { type: string, enum: [steel, rigid] }
            - type: object
              additionalProperties: false
              properties:
                type:
                  default: steel
                  oneOf:
                    - { type: string, enum: [steel, rigid] }
                    - type: object
                      additionalProperties: false
                      required: [youngs_modulus_pa, poisson_ratio, density_kg_m3]
                      properties:
                        youngs_modulus_pa: { type: number, minimum: 1.0e+6, maximum: 1.0e+13, description: "a plate from rubber (about 1e6 Pa) to the stiffest solids" }
                        poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
                        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
                inclination_deg: { type: number, minimum: 0, maximum: 80, default: 0, description: "the impact angle from the plate normal of a vertical fall" }
                thickness_m: { type: number, minimum: 0.0001, maximum: 10, default: 0.03 }
                width_m: { type: number, minimum: 0.001, maximum: 100, default: 0.21 }
        tangential:
          type: object
          additionalProperties: false
          required: [friction_coefficient]
          description: "default: the preset's μ fitted to Fig. 36; frictionless without a preset"
          properties:
            friction_coefficient: { type: number, minimum: 0, maximum: 2 }
            stiffness_ratio: { type: number, exclusiveMinimum: 0, maximum: 10 }
        camera:
          description: "the camera films every drop unless false; defaults from the paper (4000 fps, 512 × 256 px)"
          oneOf:
            - { type: boolean }
            - $ref: "#/components/schemas/Camera"
        tolerance: { type: number, exclusiveMinimum: 0, maximum: 1, default: 0.001, description: "an effect is included where its estimated relative size exceeds this" }
        model: { type: string, enum: [reduced, full], default: reduced }
        solver:
          type: object
          additionalProperties: false
          properties:
            method: { type: string, enum: [auto, energy_quadrature, dopri5, dop853], default: auto, description: "energy_quadrature solves the contact from its energy balance: only normal impacts (no inclination, spin or tangential friction) of rate-independent laws with a closed-form loading work, whose loading work reaches the impact energy and whose force at the maximum overlap exceeds the weight; other scenes are refused at solver/method (\"energy_quadrature cannot solve this scene\", with the reason): use auto" }
            rtol: { type: number, minimum: 1.0e-14, maximum: 0.1, default: 1.0e-8 }
        sweep:
          type: object
          additionalProperties: false
          description: "one of the two, 1 to 200 values"
          allOf:
            - if: { required: [velocities_m_per_s] }
              then: { not: { required: [angles_deg] } }
              else: { required: [angles_deg] }
          properties:
            velocities_m_per_s: { type: array, minItems: 1, maxItems: 200, items: { type: number, minimum: 0.01, maximum: 100, description: "at least 1 cm/s, as impact_velocity_m_per_s" } }
            angles_deg: { type: array, minItems: 1, maxItems: 200, items: { type: number, minimum: 0, maximum: 80 } }
    DropFramesRequest:
      examples:
        - { material: "gamma_alumina", height_m: 0.3, frames_png: { around_impact: 2, tile_px: 64 } }
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, density_kg_m3, law] }
        - if: { required: [height_m] }
          then: { not: { required: [impact_velocity_m_per_s] } }
      type: object
      additionalProperties: false
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id (its d50, ρ, drop-rig law, fitted friction and variability)" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        height_m: { type: number, minimum: 0.001, maximum: 100, description: "release height of the granule's lowest point above the plate, at least 1 mm (below it the air cushion between granule and plate and the granule's own size govern the approach, and the camera sees no fall to fit; default 0.1 m)" }
        impact_velocity_m_per_s: { type: number, minimum: 0.01, maximum: 100, description: "instead of height_m: no fall is simulated; at least 1 cm/s (slower approaches are governed by the air cushion and adhesion, which the rig does not model)" }
        air:
          description: '"air" (default: the library''s, 1.19 kg/m³, 1.8e-5 Pa s), "vacuum", or a fluid of your own. The granule must be able to fall through it: a fluid at least as dense as the granule (it floats), or one so viscous that the granule would not reach the plate within the rig''s flight limit (Stokes settling, the limit 20·√(2(h + d)/g) + 1 s) or would need more than 30000 flight steps (the Stokes relaxation time (ρ1 + ½ρ_f)d²/(18η) against the fall time), is refused at this fluid''s field; with the library''s air such a granule (below about 10 µm) is refused at the field you sent (diameter_m, density_kg_m3 or height_m)'
          oneOf:
            - { type: string, enum: [air, vacuum] }
            - type: object
              additionalProperties: false
              required: [density_kg_m3, viscosity_pa_s]
              properties:
                density_kg_m3: { type: number, minimum: 0.001, maximum: 2000, description: "kg/m³, from a rough vacuum (about 1 mbar; below it use \"vacuum\") and below the granule's density" }
                viscosity_pa_s: { type: number, minimum: 1.0e-6, maximum: 10, description: "Pa·s, from below any gas (hydrogen 8.8e-6) to beyond glycerol" }
        gravity_m_per_s2: { type: number, minimum: 0.1, maximum: 1000, default: 9.81, description: "a free fall needs gravity: at least 0.1 m/s²" }
        target:
          oneOf:
            - { type: string, enum: [steel, rigid] }
            - type: object
              additionalProperties: false
              properties:
                type:
                  default: steel
                  oneOf:
                    - { type: string, enum: [steel, rigid] }
                    - type: object
                      additionalProperties: false
                      required: [youngs_modulus_pa, poisson_ratio, density_kg_m3]
                      properties:
                        youngs_modulus_pa: { type: number, minimum: 1.0e+6, maximum: 1.0e+13, description: "a plate from rubber (about 1e6 Pa) to the stiffest solids" }
                        poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
                        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
                inclination_deg: { type: number, minimum: 0, maximum: 80, default: 0, description: "the impact angle from the plate normal of a vertical fall" }
                thickness_m: { type: number, minimum: 0.0001, maximum: 10, default: 0.03 }
                width_m: { type: number, minimum: 0.001, maximum: 100, default: 0.21 }
        tangential:
          type: object
          additionalProperties: false
          required: [friction_coefficient]
          description: "default: the preset's μ fitted to Fig. 36; frictionless without a preset"
          properties:
            friction_coefficient: { type: number, minimum: 0, maximum: 2 }
            stiffness_ratio: { type: number, exclusiveMinimum: 0, maximum: 10 }
        camera:
          description: "the frames need the camera: true or its settings (false is refused); defaults from the paper (4000 fps, 512 × 256 px)"
          oneOf:
            - { type: boolean, const: true }
            - $ref: "#/components/schemas/Camera"
        tolerance: { type: number, exclusiveMinimum: 0, maximum: 1, default: 0.001, description: "an effect is included where its estimated relative size exceeds this" }
        model: { type: string, enum: [reduced, full], default: reduced }
        solver:
          type: object
          additionalProperties: false
          properties:
            method: { type: string, enum: [auto, energy_quadrature, dopri5, dop853], default: auto, description: "energy_quadrature solves the contact from its energy balance: only normal impacts (no inclination, spin or tangential friction) of rate-independent laws with a closed-form loading work, whose loading work reaches the impact energy and whose force at the maximum overlap exceeds the weight; other scenes are refused at solver/method (\"energy_quadrature cannot solve this scene\", with the reason): use auto" }
            rtol: { type: number, minimum: 1.0e-14, maximum: 0.1, default: 1.0e-8 }
        frames_png:
          type: object
          additionalProperties: false
          properties:
            frame: { type: integer, minimum: 0, description: "a frame of the film in which the granule is seen (another frame number is refused, naming the frames that show it)" }
            around_impact: { type: integer, minimum: 0, maximum: 20, default: 4 }
            tile_px: { type: integer, minimum: 16, maximum: 512, default: 96 }
    Velocity:
      type: object
      required: [x_m_per_s, z_m_per_s]
      properties:
        x_m_per_s: { type: number }
        z_m_per_s: { type: number, description: "positive upwards" }
    ModelReport:
      type: array
      items:
        type: object
        required: [effect, estimate, included, reason]
        properties:
          effect: { type: string }
          estimate: { type: number, description: "estimated relative size on the reported results" }
          included: { type: boolean }
          reason: { type: string }
    FilmMeasurement:
      type: object
      required: [restitution, restitution_uncertainty, impact_velocity, rebound_velocity, rebound_angle_deg, rebound_angle_uncertainty_deg, evaluated_at_s, frames_fitted, rms_residual_m]
      properties:
        restitution: { type: number }
        restitution_uncertainty: { type: number, description: "standard error from the joint fit of the track on both sides with the pixel phase's error modelled (docs/PHYSICS.md, the camera's uncertainty)" }
        tangential_restitution: { type: [number, "null"] }
        tangential_restitution_uncertainty: { type: [number, "null"], description: "standard error of tangential_restitution, like restitution_uncertainty" }
        impact_velocity: { $ref: "#/components/schemas/Velocity" }
        rebound_velocity: { $ref: "#/components/schemas/Velocity" }
        rebound_angle_deg: { type: number }
        rebound_angle_uncertainty_deg: { type: number }
        angular_velocity_rad_per_s: { type: [number, "null"], description: "from the marker, positive rolling down-slope" }
        angular_velocity_uncertainty_rad_per_s: { type: [number, "null"] }
        evaluated_at_s: { type: array, items: { type: number } }
        frames_fitted: { type: array, items: { type: integer } }
        rms_residual_m: { type: number }
    FrameRow:
      type: object
      required: [frame, time_s, x_px, y_px, x_m, z_m]
      properties:
        frame: { type: integer }
        time_s: { type: number }
        x_px: { type: number }
        y_px: { type: number, description: "rows grow downwards" }
        x_m: { type: number }
        z_m: { type: number, description: "height of the centre, up" }
        marker_angle_rad: { type: [number, "null"] }
    DropResponse:
      type: object
      required: [impact_velocity_m_per_s, impact_velocity, rebound_velocity_m_per_s, rebound_velocity, restitution, rebound_angle_deg, angular_velocity_rad_per_s, impact, trajectory, model_report, warnings, model, solver]
      properties:
        impact_velocity_m_per_s: { type: number }
        impact_velocity: { $ref: "#/components/schemas/Velocity" }
        rebound_velocity_m_per_s: { type: number }
        rebound_velocity: { $ref: "#/components/schemas/Velocity" }
        restitution:
          type: object
          required: ["true"]
          properties:
            "true": { type: number, description: "e_n from the velocities at contact, normal to the plate" }
            tangential_true: { type: [number, "null"] }
            camera: { type: [number, "null"] }
            camera_uncertainty: { type: [number, "null"] }
            camera_tangential: { type: [number, "null"] }
            from_heights: { type: [number, "null"], description: "√(h_R/h), biased low by drag; null on an inclined plate, where it is no measure of e" }
        rebound_height_m: { type: [number, "null"] }
        rebound_angle_deg: { type: number, description: "from the plate normal, positive down-slope" }
        angular_velocity_rad_per_s: { type: number, description: "after the impact, positive rolling down-slope" }
        fall_time_s: { type: [number, "null"] }
        camera:
          type: [object, "null"]
          required: [frames_tracked, frames_lost, first_frame_s]
          properties:
            frames_tracked: { type: integer }
            frames_lost: { type: integer }
            first_frame_s: { type: number }
            measurement: { oneOf: [{ type: "null" }, { $ref: "#/components/schemas/FilmMeasurement" }] }
            error: { type: [string, "null"] }
        frames: { type: [array, "null"], items: { $ref: "#/components/schemas/FrameRow" } }
        impact:
          type: object
          description: "the engine's result, as in ImpactResponse (without model)"
          required: [restitution, contact_time_s, max_force_n, max_overlap_m, rebound_velocity_m_per_s, solver]
          properties:
            restitution: { type: number }
            contact_time_s: { type: number }
            max_force_n: { type: number }
            max_overlap_m: { type: number }
            rebound_velocity_m_per_s: { type: number }
            tangential: { $ref: "#/components/schemas/TangentialResult" }
            solver: { $ref: "#/components/schemas/SolverReport" }
        trajectory:
          type: object
          required: [time_s, x_m, z_m, vx_m_per_s, vz_m_per_s]
          properties:
            time_s: { type: array, items: { type: number } }
            x_m: { type: array, items: { type: number } }
            z_m: { type: array, items: { type: number } }
            vx_m_per_s: { type: array, items: { type: number } }
            vz_m_per_s: { type: array, items: { type: number } }
        target:
          type: [object, "null"]
          properties:
            longitudinal_wave_speed_m_per_s: { type: number, description: "Eq. 52" }
            transversal_wave_speed_m_per_s: { type: number }
            minimum_thickness_m: { type: number, description: "Eq. 51, δ > v_l t_c/2" }
            minimum_width_m: { type: number }
            thick_enough: { type: boolean }
            wide_enough: { type: boolean }
        model_report: { $ref: "#/components/schemas/ModelReport" }
        warnings: { type: array, items: { type: string } }
        model: { type: object }
        solver: { type: object, required: [wall_time_s] }
        svg:
          type: object
          required: [trajectory, restitution]
          properties:
            trajectory: { type: string }
            restitution: { type: string }
    Stats:
      type: object
      required: [mean, std, n]
      properties:
        mean: { type: [number, "null"] }
        std: { type: number }
        n: { type: integer }
    DropSeriesResponse:
      type: object
      required: [drops, valid_drops, valid_fraction, end_reason, end_detail, restitution_normal, rebound_angle_deg, histogram, variability, model_report, warnings, model, solver]
      properties:
        drops: { type: integer }
        valid_drops: { type: integer }
        valid_fraction: { type: number }
        end_reason: { type: string, enum: [complete, max_drops, time_limit] }
        end_detail: { type: string }
        restitution_normal: { $ref: "#/components/schemas/Stats" }
        restitution_normal_measured_by: { type: string }
        rebound_angle_deg: { $ref: "#/components/schemas/Stats" }
        tilt_bias:
          description: "the contact normal's tilt's bias on e_n over the valid drops: the true e_n against the plate less the granules' own e_n along their tilted contact normals (null without valid drops)"
          type: [object, "null"]
          required: [restitution_normal, relative, note]
          properties:
            restitution_normal: { type: number, description: "mean bias of e_n" }
            relative: { type: number, description: "the bias over the mean e_n along the contact normals" }
            note: { type: string }
        histogram:
          type: object
          required: [bin_lower_edges, bin_width, counts]
          properties:
            bin_lower_edges: { type: array, items: { type: number } }
            bin_width: { type: number }
            counts: { type: array, items: { type: integer } }
        paper: { type: [object, "null"] }
        variability: { type: object }
        seed: { type: integer }
        single_drops: { type: [array, "null"], items: { type: object } }
        model_report: { $ref: "#/components/schemas/ModelReport" }
        warnings: { type: array, items: { type: string } }
        model: { type: object }
        solver: { type: object }
    DropSweepResponse:
      type: object
      required: [over, points, complete, model_report, warnings, model, solver]
      properties:
        over: { type: string, enum: [velocity_m_per_s, angle_deg] }
        points:
          type: array
          items:
            type: object
            required: [restitution_normal, rebound_angle_deg, angular_velocity_rad_per_s, contact_time_s, max_force_n]
            properties:
              velocity_m_per_s: { type: number }
              angle_deg: { type: number }
              restitution_normal: { type: number }
              restitution_tangential: { type: [number, "null"] }
              rebound_angle_deg: { type: number }
              angular_velocity_rad_per_s: { type: number }
              camera_restitution: { type: [number, "null"] }
              camera_uncertainty: { type: [number, "null"] }
              contact_time_s: { type: number }
              max_force_n: { type: number }
        complete: { type: boolean, description: "false when the time budget ended the sweep early" }
        model_report: { $ref: "#/components/schemas/ModelReport" }
        warnings: { type: array, items: { type: string } }
        model: { type: object }
        solver: { type: object }
    FilmTableRequest:
      examples:
        - { fps: 4000, pixel_size_m: 6.0e-05, frames: [{ frame: 0, x_px: 100.0, y_px: 77.0417 }, { frame: 1, x_px: 100.0, y_px: 83.0926 }, { frame: 2, x_px: 100.0, y_px: 89.1537 }, { frame: 3, x_px: 100.0, y_px: 95.2251 }, { frame: 4, x_px: 100.0, y_px: 101.3067 }, { frame: 5, x_px: 100.0, y_px: 107.3984 }, { frame: 6, x_px: 100.0, y_px: 113.5004 }, { frame: 7, x_px: 100.0, y_px: 119.6126 }, { frame: 8, x_px: 100.0, y_px: 125.735 }, { frame: 9, x_px: 100.0, y_px: 131.8676 }, { frame: 10, x_px: 100.0, y_px: 138.0104 }, { frame: 11, x_px: 100.0, y_px: 144.1634 }, { frame: 12, x_px: 100.0, y_px: 150.3267 }, { frame: 13, x_px: 100.0, y_px: 156.5001 }, { frame: 14, x_px: 100.0, y_px: 162.6838 }, { frame: 15, x_px: 100.0, y_px: 168.8776 }, { frame: 16, x_px: 100.0, y_px: 175.0817 }, { frame: 17, x_px: 100.0, y_px: 181.2959 }, { frame: 18, x_px: 100.0, y_px: 187.5204 }, { frame: 19, x_px: 100.0, y_px: 193.7551 }, { frame: 20, x_px: 100.0, y_px: 200.0 }, { frame: 21, x_px: 100.0, y_px: 195.6301 }, { frame: 22, x_px: 100.0, y_px: 191.2704 }, { frame: 23, x_px: 100.0, y_px: 186.9209 }, { frame: 24, x_px: 100.0, y_px: 182.5817 }, { frame: 25, x_px: 100.0, y_px: 178.2526 }, { frame: 26, x_px: 100.0, y_px: 173.9338 }, { frame: 27, x_px: 100.0, y_px: 169.6251 }, { frame: 28, x_px: 100.0, y_px: 165.3267 }, { frame: 29, x_px: 100.0, y_px: 161.0384 }, { frame: 30, x_px: 100.0, y_px: 156.7604 }, { frame: 31, x_px: 100.0, y_px: 152.4926 }, { frame: 32, x_px: 100.0, y_px: 148.235 }, { frame: 33, x_px: 100.0, y_px: 143.9876 }, { frame: 34, x_px: 100.0, y_px: 139.7504 }, { frame: 35, x_px: 100.0, y_px: 135.5234 }, { frame: 36, x_px: 100.0, y_px: 131.3067 }, { frame: 37, x_px: 100.0, y_px: 127.1001 }, { frame: 38, x_px: 100.0, y_px: 122.9038 }, { frame: 39, x_px: 100.0, y_px: 118.7176 }] }
      type: object
      additionalProperties: false
      required: [fps, pixel_size_m, frames]
      properties:
        fps: { type: number, minimum: 1, maximum: 1.0e+7 }
        pixel_size_m: { type: number, minimum: 1.0e-9, maximum: 1 }
        inclination_deg: { type: number, minimum: 0, maximum: 80, default: 0 }
        plate_row_px: { type: number, minimum: -1000000, maximum: 1000000 }
        diameter_m: { type: number, minimum: 1.0e-7, maximum: 1 }
        fit_frames: { type: integer, minimum: 4, maximum: 200, default: 10 }
        frame_times_s: { type: array, items: { type: number }, description: "time of each row in order (increasing), s; default frame/fps" }
        gravity_m_per_s2: { type: number, minimum: 0.1, maximum: 1000, default: 9.80665 }
        frames:
          type: array
          maxItems: 4000
          items:
            type: object
            additionalProperties: false
            required: [frame, x_px, y_px]
            properties:
              frame: { type: integer, minimum: 0 }
              x_px: { type: number }
              y_px: { type: number }
    FilmAnalysis:
      type: object
      required: [source, frames, frames_tracked, frames_without_granule, frames_without_granule_numbers, frames_without_granule_reasons, frames_with_other_objects, frames_missing, frame_times, evaluated, warnings, settings, solver]
      properties:
        source: { type: string }
        frames: { type: array, items: { $ref: "#/components/schemas/FrameRow" } }
        frames_tracked: { type: integer }
        frames_without_granule: { type: integer }
        frames_without_granule_numbers: { type: array, items: { type: integer }, description: "the first 100" }
        frames_without_granule_reasons:
          type: array
          items: { type: object, required: [frames, reason], properties: { frames: { type: integer }, reason: { type: string } } }
        frames_with_other_objects: { type: integer }
        frames_missing:
          type: array
          description: "gaps in the frame numbers"
          items: { type: object, required: [after_frame, missing], properties: { after_frame: { type: integer }, missing: { type: integer } } }
        frame_times: { type: string, description: "where the frame times came from" }
        radius_px: { type: [number, "null"] }
        tracked_diameter_m: { type: [number, "null"] }
        frame_size_px: { type: [array, "null"], items: { type: integer } }
        bit_depth: { type: [string, "null"] }
        background:
          oneOf:
            - { type: "null" }
            - type: object
              required: [frames_sampled, pedestal_level, noise_level, threshold_level]
              properties:
                frames_sampled: { type: integer }
                pedestal_level: { type: number }
                noise_level: { type: number }
                threshold_level: { type: number }
        evaluated: { type: string }
        implied_gravity_m_per_s2:
          oneOf:
            - { type: "null" }
            - { type: object, required: [value, std], properties: { value: { type: number }, std: { type: number } } }
        measurement: { oneOf: [{ type: "null" }, { $ref: "#/components/schemas/FilmMeasurement" }] }
        error: { type: [string, "null"] }
        warnings: { type: array, items: { type: string } }
        settings: { type: object }
        solver: { type: object }
    Problem:
      type: object
      required: [status, title, detail, errors]
      properties:
        status: { type: integer }
        title: { type: string }
        detail: { type: string }
        errors:
          type: array
          items:
            type: object
            required: [field, message]
            properties:
              field: { type: string, description: "JSON pointer, e.g. /law/poisson_ratio ('' for the whole body)" }
              message: { type: string, description: "value and allowed range" }
    Health:
      type: object
      required: [status, version]
      properties:
        status: { const: ok }
        version: { type: string }
    Parameter:
      type: object
      description: "A value in SI units with its standard deviation and its source."
      required: [value, unit, source]
      properties:
        value: { type: number }
        std: { type: number }
        unit: { type: string }
        source: { type: string }
    Calibration:
      type: object
      required: [parameter, value, unit, method]
      properties:
        parameter: { type: string }
        value: { type: number }
        unit: { type: string }
        method: { type: string, description: "how the value was obtained" }
    Material:
      type: object
      required: [id, name, diameter, diameter_range_m, density, poisson_ratio, breakage_force, yield_pressure, calibrations, default_laws]
      properties:
        id: { type: string }
        name: { type: string }
        composition: { type: string }
        behaviour: { type: string }
        diameter: { $ref: "#/components/schemas/Parameter" }
        diameter_range_m: { type: array, items: { type: number }, minItems: 2, maxItems: 2 }
        density: { $ref: "#/components/schemas/Parameter" }
        poisson_ratio: { $ref: "#/components/schemas/Parameter" }
        youngs_modulus: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        breakage_force: { $ref: "#/components/schemas/Parameter" }
        yield_force: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        yield_displacement: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }], description: "total of both contacts, m" }
        stiffness_elastic: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        stiffness_elastic_plastic: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        stiffness_plastic: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        area_coefficient_at_breakage: { type: [number, "null"] }
        yield_pressure: { $ref: "#/components/schemas/Parameter" }
        restitution_normal: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        walton_braun_unloading_stiffness: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        equivalent_restitution: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        table5:
          oneOf:
            - { type: "null" }
            - type: object
              required: [force_n, energies_j]
              properties:
                force_n: { type: number }
                energies_j:
                  type: array
                  description: "[name, experimental J, theoretical J]"
                  items: { type: array, prefixItems: [{ type: string }, { type: number }, { type: number }] }
        cyclic_alpha: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        cyclic_first_plastic_displacement: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }] }
        calibrations: { type: array, items: { $ref: "#/components/schemas/Calibration" } }
        default_laws:
          type: object
          required: [drop, compression]
          properties:
            drop: { $ref: "#/components/schemas/LawEcho" }
            compression: { $ref: "#/components/schemas/LawEcho" }
            compression_geometry: { type: string }
    MaterialList:
      type: object
      required: [materials, target, air]
      properties:
        materials: { type: array, items: { $ref: "#/components/schemas/Material" } }
        target:
          type: object
          required: [youngs_modulus, poisson_ratio, density, thickness, width]
          properties:
            youngs_modulus: { $ref: "#/components/schemas/Parameter" }
            poisson_ratio: { $ref: "#/components/schemas/Parameter" }
            density: { $ref: "#/components/schemas/Parameter" }
            thickness: { $ref: "#/components/schemas/Parameter" }
            width: { $ref: "#/components/schemas/Parameter" }
        air:
          type: object
          required: [viscosity, density]
          properties:
            viscosity: { $ref: "#/components/schemas/Parameter" }
            density: { $ref: "#/components/schemas/Parameter" }
    ModelParameter:
      type: object
      required: [name, unit, default, description]
      properties:
        name: { type: string }
        unit: { type: string }
        default: {}
        description: { type: string }
    Models:
      type: object
      required: [laws, methods, integrators, tangential, conventions]
      properties:
        laws:
          type: array
          items:
            type: object
            required: [type, title, equations, validity, friction_normal_force, parameters]
            properties:
              type: { type: string }
              title: { type: string }
              equations: { type: string }
              validity: { type: string }
              friction_normal_force: { type: string, description: "the normal force F_n of Coulomb's limit |F_t| ≤ μF_n in an oblique impact, and why" }
              parameters:
                type: array
                items:
                  type: object
                  required: [name, unit, kind, default, description]
                  properties:
                    name: { type: string }
                    unit: { type: string }
                    kind: { type: string, enum: [number, choice] }
                    default: { type: string }
                    description: { type: string }
                    minimum: { type: number }
                    maximum: { type: number }
                    minimum_excluded: { type: boolean }
                    maximum_excluded: { type: boolean }
                    values: { type: array, items: { type: string } }
        methods:
          type: array
          items:
            type: object
            required: [method, default, description]
            properties:
              method: { type: string, enum: [auto, energy_quadrature] }
              default: { type: boolean }
              description: { type: string }
        integrators:
          type: array
          items:
            type: object
            required: [method, order, adaptive, stability_bound_imaginary_axis, parameters]
            properties:
              method: { type: string }
              order: { type: integer }
              adaptive: { type: boolean }
              stability_bound_imaginary_axis: { type: [number, "null"], description: "largest ω·dt on the imaginary axis; null: unconditionally stable" }
              parameters: { type: array, items: { $ref: "#/components/schemas/ModelParameter" } }
        tangential: { type: object }
        conventions: { type: string }
    Law:
      description: 'A normal force law: `type` and that law''s parameters (SI). Elastic constants are the granule''s own (E1, ν1) and default to the preset''s; the engine combines them with the target by Eq. (4). Generated from the core''s law table (GET /api/v1/models lists the same); other fields are refused, every problem reported at once.'
      oneOf:
      - $ref: '#/components/schemas/LawHertz'
      - $ref: '#/components/schemas/LawElasticPlastic'
      - $ref: '#/components/schemas/LawPlastic'
      - $ref: '#/components/schemas/LawElasticPerfectlyPlastic'
      - $ref: '#/components/schemas/LawWaltonBraun'
      - $ref: '#/components/schemas/LawThornton'
      - $ref: '#/components/schemas/LawKelvinVoigt'
      - $ref: '#/components/schemas/LawMaxwell'
      - $ref: '#/components/schemas/LawHertzDamped'
      - $ref: '#/components/schemas/LawPowerLawPlastic'
    LawElasticPerfectlyPlastic:
      additionalProperties: false
      description: 'Elastic-perfectly plastic (force-continuous). Equations: Eq. 41 made force-continuous, corrected Eq. 42 (docs/PHYSICS.md §5.9); F_max by Eq. 64 (hertz geometry) or its truncation counterpart. Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        plastic_geometry:
          description: 'truncation: a² ≈ 2R s, plastic stiffness 2πR p_F per contact (Eqs. 33–36, 41; F_max = F_F√((12/5)(v/v_F)² − 7/5)); hertz: a² = R s, πR p_F (Thornton; Eq. 64); default: truncation'
          enum:
          - truncation
          - hertz
          type: string
        poisson_ratio:
          description: 'granule Poisson ratio ν1; default: the preset''s ν1 (0.25, assumed: the paper gives none)'
          exclusiveMaximum: 0.5
          minimum: 0.0
          type: number
        type:
          const: elastic_perfectly_plastic
        unloading:
          description: 'hertzian: Hertz from the flattened contact (R_p = (2/3)E* a³/F_max, docs/PHYSICS.md §5.7a); linear: k_U (§5.7b); rigid: no recovery; default: linear when unloading_stiffness_n_per_m is given, else hertzian'
          enum:
          - hertzian
          - linear
          - rigid
          type: string
        unloading_stiffness_n_per_m:
          description: 'k_U of linear unloading, per contact; at least the plastic loading stiffness, N/m; default: none (linear unloading needs it)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
        yield_pressure_pa:
          description: 'micro-yield pressure p_F (Eqs. 24–28), Pa; default: the preset''s p_F (route B, 6F_F/(π d s_F) at the granule''s diameter d); with E1 or ν1 given, route C (Eq. 28 from the measured F_F)'
          exclusiveMinimum: 0.0
          maximum: 100000000000.0
          type: number
        youngs_modulus_pa:
          description: 'granule Young''s modulus E1; E* follows Eq. (4) with the target, Pa; default: the preset''s E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)'
          exclusiveMinimum: 0.0
          maximum: 10000000000000.0
          type: number
      required:
      - type
      title: "Elastic-perfectly plastic (force-continuous)"
      type: object
    LawElasticPlastic:
      additionalProperties: false
      description: 'Antonyuk–Tomas elastic-plastic. Equations: Eqs. 22–32 (Hertz below s_F, Eq. 25 above). Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        poisson_ratio:
          description: 'granule Poisson ratio ν1; default: the preset''s ν1 (0.25, assumed: the paper gives none)'
          exclusiveMaximum: 0.5
          minimum: 0.0
          type: number
        type:
          const: elastic_plastic
        unloading:
          description: 'hertzian: Hertz from the flattened contact (R_p = (2/3)E* a³/F_max, docs/PHYSICS.md §5.7a); linear: k_U (§5.7b); rigid: no recovery; default: linear when unloading_stiffness_n_per_m is given, else hertzian'
          enum:
          - hertzian
          - linear
          - rigid
          type: string
        unloading_stiffness_n_per_m:
          description: 'k_U of linear unloading, per contact; at least the plastic loading stiffness, N/m; default: none (linear unloading needs it)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
        yield_pressure_pa:
          description: 'micro-yield pressure p_F (Eqs. 24–28), Pa; default: the preset''s p_F (route B, 6F_F/(π d s_F) at the granule''s diameter d); with E1 or ν1 given, route C (Eq. 28 from the measured F_F)'
          exclusiveMinimum: 0.0
          maximum: 100000000000.0
          type: number
        youngs_modulus_pa:
          description: 'granule Young''s modulus E1; E* follows Eq. (4) with the target, Pa; default: the preset''s E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)'
          exclusiveMinimum: 0.0
          maximum: 10000000000000.0
          type: number
      required:
      - type
      title: "Antonyuk–Tomas elastic-plastic"
      type: object
    LawHertz:
      additionalProperties: false
      description: 'Hertz (elastic). Equations: Eqs. 6, 8, 10–12. Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        poisson_ratio:
          description: 'granule Poisson ratio ν1; default: the preset''s ν1 (0.25, assumed: the paper gives none)'
          exclusiveMaximum: 0.5
          minimum: 0.0
          type: number
        type:
          const: hertz
        youngs_modulus_pa:
          description: 'granule Young''s modulus E1; E* follows Eq. (4) with the target, Pa; default: the preset''s E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)'
          exclusiveMinimum: 0.0
          maximum: 10000000000000.0
          type: number
      required:
      - type
      title: "Hertz (elastic)"
      type: object
    LawHertzDamped:
      additionalProperties: false
      description: 'Viscoelastic Hertz (Brilliantov et al. 1996). Equations: Table 1 (Brilliantov et al. 1996; docs/PHYSICS.md §4). Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        contact_end:
          description: 'zero_force: no tension, the contact ends where the force vanishes; zero_overlap: the force may turn tensile and the contact ends at s = 0 (docs/PHYSICS.md §5.8); default: zero_force'
          enum:
          - zero_force
          - zero_overlap
          type: string
        dissipation_time_s:
          description: 'dissipative constant A, s; default: none (required)'
          maximum: 0.01
          minimum: 0.0
          type: number
        poisson_ratio:
          description: 'granule Poisson ratio ν1; default: the preset''s ν1 (0.25, assumed: the paper gives none)'
          exclusiveMaximum: 0.5
          minimum: 0.0
          type: number
        type:
          const: hertz_damped
        youngs_modulus_pa:
          description: 'granule Young''s modulus E1; E* follows Eq. (4) with the target, Pa; default: the preset''s E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)'
          exclusiveMinimum: 0.0
          maximum: 10000000000000.0
          type: number
      required:
      - type
      title: "Viscoelastic Hertz (Brilliantov et al. 1996)"
      type: object
    LawPowerLawPlastic:
      additionalProperties: false
      description: 'Power-law plastic (beyond the paper; Edinburgh-type loading and unloading). Equations: not the paper''s: F = k₁δⁿ per contact, k₁ = 2πR p_F δ_ref^{1−n}, δ_ref = R/100 (mean pressure p_F(δ/δ_ref)^{n−1} on the truncated contact of Eq. 33; n = 1 is Eq. 35); unloading F = k₁/λ_P (δⁿ − δ_pⁿ), δ_pⁿ = (1 − λ_P)δ_maxⁿ (Thakur et al. 2014 without adhesion). Validity: small strain (as the plastic law); fitted to Table 6 for zeolite 13X between 2.2 and 11.2 N: outside the fitted force range the rise of the flow pressure is an extrapolation.'
      properties:
        flow_exponent:
          description: 'exponent n of the loading branch F ∝ δⁿ: 1 constant flow pressure (Eq. 35), above 1 a pressure rising with the contact size; default: the preset''s'
          maximum: 3.0
          minimum: 1.0
          type: number
        flow_pressure_pa:
          description: 'flow pressure p_F at the reference overlap δ_ref = R/100, Pa; default: the preset''s (zeolite_13x_table6: fitted to Table 6)'
          exclusiveMinimum: 0.0
          maximum: 100000000000.0
          type: number
        modulus_exponent:
          description: 'hertzian unloading: β of the unloading modulus E*(a_max/(R/10))^β, rising with the contact size (0: constant E*); default: the preset''s, else 0'
          maximum: 2.0
          minimum: 0.0
          type: number
        plasticity_ratio:
          description: 'power unloading: λ_P = k₁/k₂, 1 nonlinear elastic, towards 0 rigid-plastic; default: the preset''s'
          exclusiveMinimum: 0.0
          maximum: 1.0
          type: number
        poisson_ratio:
          description: 'granule Poisson ratio ν1; default: the preset''s ν1 (0.25, assumed: the paper gives none)'
          exclusiveMaximum: 0.5
          minimum: 0.0
          type: number
        type:
          const: power_law_plastic
        unloading:
          description: 'power: F = k₁/λ_P (δⁿ − δ_pⁿ) (Edinburgh); hertzian: Hertz with E* from the flattened contact of radius a_max (R_p = 4E* a_max³/(3F_max)); default: power when plasticity_ratio is given, else the preset''s'
          enum:
          - power
          - hertzian
          type: string
        youngs_modulus_pa:
          description: 'granule Young''s modulus E1; E* follows Eq. (4) with the target, Pa; default: the preset''s E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)'
          exclusiveMinimum: 0.0
          maximum: 10000000000000.0
          type: number
      required:
      - type
      title: "Power-law plastic (beyond the paper; Edinburgh-type loading and unloading)"
      type: object
    LawKelvinVoigt:
      additionalProperties: false
      description: 'Kelvin–Voigt (linear spring-dashpot). Equations: Table 1 (Schäfer et al. 1996). Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        contact_end:
          description: 'zero_force: no tension, the contact ends where the force vanishes; zero_overlap: the force may turn tensile and the contact ends at s = 0 (docs/PHYSICS.md §5.8); default: zero_force'
          enum:
          - zero_force
          - zero_overlap
          type: string
        damping_n_s_per_m:
          description: 'dashpot η, N s/m; default: none (required)'
          maximum: 1000000.0
          minimum: 0.0
          type: number
        stiffness_n_per_m:
          description: 'spring stiffness k, N/m; default: none (required)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
        type:
          const: kelvin_voigt
      required:
      - type
      title: "Kelvin–Voigt (linear spring-dashpot)"
      type: object
    LawMaxwell:
      additionalProperties: false
      description: 'Maxwell (spring and dashpot in series). Equations: Table 1 (Stronge); e = exp(−π/√(4η²/(km) − 1)). Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        damping_n_s_per_m:
          description: 'series dashpot η > 0 (η = 0 would be a rigid-plastic contact), N s/m; default: none (required)'
          exclusiveMinimum: 0.0
          maximum: 1000000.0
          type: number
        stiffness_n_per_m:
          description: 'spring stiffness k, N/m; default: none (required)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
        type:
          const: maxwell
      required:
      - type
      title: "Maxwell (spring and dashpot in series)"
      type: object
    LawPlastic:
      additionalProperties: false
      description: 'Perfectly plastic. Equations: Eqs. 33–36, 40 (F = 2πR p_F s per contact). Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        type:
          const: plastic
        unloading:
          description: 'linear: k_U ≥ 2πR p_F; rigid: no recovery (e = 0); default: linear when unloading_stiffness_n_per_m is given, else rigid'
          enum:
          - linear
          - rigid
          type: string
        unloading_stiffness_n_per_m:
          description: 'k_U of linear unloading, per contact; at least the plastic loading stiffness, N/m; default: none (linear unloading needs it)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
        yield_pressure_pa:
          description: 'plastic yield pressure p_F, Pa; default: the preset''s p_F (k_n,pl,g/(2πR1), Table 3)'
          exclusiveMinimum: 0.0
          maximum: 100000000000.0
          type: number
      required:
      - type
      title: "Perfectly plastic"
      type: object
    LawThornton:
      additionalProperties: false
      description: 'Thornton (1997) elastic-perfectly plastic. Equations: Table 1, Thornton (1997): Hertz geometry, Hertzian unloading. Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        poisson_ratio:
          description: 'granule Poisson ratio ν1; default: the preset''s ν1 (0.25, assumed: the paper gives none)'
          exclusiveMaximum: 0.5
          minimum: 0.0
          type: number
        type:
          const: thornton
        yield_pressure_pa:
          description: 'limiting contact pressure p_y, Pa; default: the preset''s p_F (as for the elastic-plastic law)'
          exclusiveMinimum: 0.0
          maximum: 100000000000.0
          type: number
        youngs_modulus_pa:
          description: 'granule Young''s modulus E1; E* follows Eq. (4) with the target, Pa; default: the preset''s E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)'
          exclusiveMinimum: 0.0
          maximum: 10000000000000.0
          type: number
      required:
      - type
      title: "Thornton (1997) elastic-perfectly plastic"
      type: object
    LawWaltonBraun:
      additionalProperties: false
      description: 'Walton–Braun (linear hysteresis). Equations: Eq. 46 (e = √(k_L/k_U)). Validity: small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5).'
      properties:
        loading_stiffness_n_per_m:
          description: 'loading stiffness k_L, N/m; default: the preset''s k_n,el-pl,g (Table 3; docs/PHYSICS.md §2.7)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
        type:
          const: walton_braun
        unloading_slope_per_m:
          description: 'S of k_U = k_L + S F_max, instead of a constant k_U (docs/PHYSICS.md §4), 1/m; default: none (use a constant k_U)'
          maximum: 1000000000.0
          minimum: 0.0
          type: number
        unloading_stiffness_n_per_m:
          description: 'constant unloading stiffness k_U ≥ k_L, N/m; default: the preset''s k_U (§4.5.1, or calibrated to e_n)'
          exclusiveMinimum: 0.0
          maximum: 1000000000000.0
          type: number
      required:
      - type
      title: "Walton–Braun (linear hysteresis)"
      type: object
    LawEcho:
      type: object
      description: "A law with the effective constants it was built with."
      required: [type]
      properties:
        type: { type: string }
    Target:
      oneOf:
        - { type: string, enum: [steel, rigid], default: steel, description: "steel (the default): the rig's plate (E = 210 GPa, ν = 0.25), its compliance in E* by Eq. 4; rigid: E2 → ∞" }
        - type: object
          additionalProperties: false
          required: [youngs_modulus_pa, poisson_ratio]
          description: "An elastic wall, or a second granule when diameter_m and density_kg_m3 are given (Eqs. 5, 14); density_kg_m3 without diameter_m is refused (a wall's density does not enter)."
          properties:
            youngs_modulus_pa: { type: number, exclusiveMinimum: 0, maximum: 1.0e+13 }
            poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
            density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
            diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 10 }
    WallTarget:
      description: "The wall of a granule–wall contact (the DEM export calibrates those only): steel, rigid, or an elastic wall; a second granule (diameter_m, density_kg_m3) is refused."
      oneOf:
        - { type: string, enum: [steel, rigid], default: steel, description: "steel (the default): the rig's plate (E = 210 GPa, ν = 0.25); rigid: E2 → ∞" }
        - type: object
          additionalProperties: false
          required: [youngs_modulus_pa, poisson_ratio]
          description: "An elastic wall (Eq. 4)."
          properties:
            youngs_modulus_pa: { type: number, exclusiveMinimum: 0, maximum: 1.0e+13 }
            poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
    Solver:
      type: object
      additionalProperties: false
      properties:
        method:
          type: string
          enum: [auto, energy_quadrature, euler, symplectic_euler, verlet, rk4, dopri5, dop853, implicit_midpoint]
          default: auto
          description: "auto: energy_quadrature for normal impacts of rate-independent laws, dop853 otherwise (solver.method and solver.method_reason say which ran). energy_quadrature solves the contact from its energy balance: only normal impacts (no inclination, spin or tangential friction) of rate-independent laws with a closed-form loading work, whose loading work reaches the impact energy and whose force at the maximum overlap exceeds the weight; other scenes are refused at solver/method (\"energy_quadrature cannot solve this scene\", with the reason): use auto. Options a method does not use are answered with a warning in solver.warnings."
        rtol: { type: number, minimum: 1.0e-14, maximum: 0.1, default: 1.0e-8, description: "target relative accuracy of e and t_c (adaptive methods and auto)" }
        dt_s: { type: number, exclusiveMinimum: 0, maximum: 1, description: "fixed step, s (fixed-step methods; default: estimated contact time / 100); refused beyond the stability bound unless on_unstable = run, and beyond 2e6 steps" }
        events: { type: boolean, default: true, description: "fixed-step methods: locate events and restart the step there" }
        on_unstable: { type: string, enum: [refuse, run], default: refuse }
    ImpactRequest:
      examples:
        - { material: "gamma_alumina", law: { type: "elastic_plastic" }, velocity_m_per_s: 5 }
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, density_kg_m3, law] }
      type: object
      additionalProperties: false
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id that fills defaults" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 10, description: "granule diameter, m: any size the laws hold for (their validity is the strain s_max/R, checked for each impact); 10 m only keeps the numbers in range" }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        target: { $ref: "#/components/schemas/Target" }
        velocity_m_per_s: { type: number, exclusiveMinimum: 0, maximum: 100, default: 2, description: "impact speed (magnitude), m/s" }
        angle_deg: { type: number, minimum: 0, maximum: 89.9, default: 0, description: "impact angle, degrees from the normal of the target (0: normal impact)" }
        spin_rad_per_s: { type: number, minimum: -1.0e+6, maximum: 1.0e+6, default: 0, description: "spin at impact about the axis normal to the plane of impact, rad/s, positive in the rolling sense of the tangential motion (ω = v_t/R rolls without slip); needs tangential for friction" }
        prior_max_overlap_m: { type: number, minimum: 0, description: "largest overlap of an earlier load of the same contact (history in), m, at most the granule radius / 2: the contact reloads elastically up to it; rate-independent laws" }
        tangential:
          type: object
          additionalProperties: false
          required: [friction_coefficient]
          properties:
            friction_coefficient: { type: number, minimum: 0, maximum: 2 }
            stiffness_ratio: { type: number, exclusiveMinimum: 0, maximum: 10 }
        solver: { $ref: "#/components/schemas/Solver" }
        curve_points: { type: integer, minimum: 0, maximum: 10000, default: 200, description: "points of the sampled curve, from contact start (t = 0) to separation. The integrators sample at equal times; energy_quadrature at equal steps of its variable φ (s = s_max sin²φ) on each branch, about half on each, with the maximum overlap a point: unequal times, each within 1e-11 of the contact time" }
        svg: { type: boolean, default: false, description: "add both charts (force against overlap and against time, SVG) to the JSON response as svg.force_overlap and svg.force_time" }
        initial_gap_m: { type: number, minimum: 0, maximum: 10, default: 0, description: "distance to the target at t = 0, m; the approach is free flight (exact), the contact curve starts at contact" }
        gravity_m_per_s2: { type: number, minimum: 0, maximum: 10000, default: 0, description: "body-force acceleration towards the target, m/s² (0: neglected; 9.81 for a drop); kept exactly by energy_quadrature and by the integrators' analytic ends" }
        record_flight:
          type: object
          additionalProperties: false
          required: [rebound_time_s]
          description: "record the free flight (no drag) before contact and for rebound_time_s after separation; times from t = 0 at the starting gap"
          properties:
            rebound_time_s: { type: number, minimum: 0, maximum: 10 }
            points: { type: integer, minimum: 2, maximum: 10000, default: 50 }
    Trajectory:
      type: object
      description: "free flight along the normal; height from the target's surface (positive away), velocity positive away from the target"
      required: [time_s, height_m, velocity_m_per_s]
      properties:
        time_s: { type: array, items: { type: number } }
        height_m: { type: array, items: { type: number } }
        velocity_m_per_s: { type: array, items: { type: number } }
    CompressionStep:
      description: "one step of a program, chosen by `type`: load, unload, hold, cycle (count repetitions of its own steps; cycles nest at most 3 deep) or rotate (the granule turned between tests). Before running, each step's target is checked against the state it starts from (422 at the step's field, in words): a load whose force_n is below the force it starts from (after a pretest: the trigger force) or whose displacement_m is behind the punch, an unload whose force_n is above it or with nothing loaded (`/type`), a rotate under load (`/type`), a load until break with breakage off (`/until`), and a target the law reaches only with each contact pressed past 0.5 of the granule radius (s/d > 0.5, the law table's small-strain limit; a target beyond the breakage force ends at the breakage and is checked there). A test whose largest displacement exceeds s/d = 0.05 runs with a warning naming the ratio."
      oneOf:
        - $ref: "#/components/schemas/LoadStep"
        - $ref: "#/components/schemas/UnloadStep"
        - $ref: "#/components/schemas/HoldStep"
        - $ref: "#/components/schemas/CycleStep"
        - $ref: "#/components/schemas/RotateStep"
      discriminator:
        propertyName: type
        mapping:
          load: "#/components/schemas/LoadStep"
          unload: "#/components/schemas/UnloadStep"
          hold: "#/components/schemas/HoldStep"
          cycle: "#/components/schemas/CycleStep"
          rotate: "#/components/schemas/RotateStep"
    LoadStep:
      type: object
      additionalProperties: false
      required: [type, until]
      description: "press at speed_m_per_s (control position) or at force_rate_n_per_s (control force) until the end criterion"
      properties:
        type: { type: string, const: load }
        control: { type: string, enum: [position, force], default: position }
        speed_m_per_s: { type: number, minimum: 1.0e-9, maximum: 0.01, default: 2.0e-5 }
        force_rate_n_per_s: { type: number, exclusiveMinimum: 0, maximum: 10000, default: 1 }
        until: { $ref: "#/components/schemas/LoadEnd" }
    UnloadStep:
      type: object
      additionalProperties: false
      required: [type]
      description: "withdraw the punch at speed_m_per_s (control position) or lower the force at force_rate_n_per_s on the unloading branch (control force) until the end criterion (default: the force is 0); the machine pauses machine.reversal_pause_s before it"
      properties:
        type: { type: string, const: unload }
        control: { type: string, enum: [position, force], default: position }
        speed_m_per_s: { type: number, minimum: 1.0e-9, maximum: 0.01, default: 2.0e-5 }
        force_rate_n_per_s: { type: number, exclusiveMinimum: 0, maximum: 10000, default: 1 }
        until: { $ref: "#/components/schemas/UnloadEnd" }
    HoldStep:
      type: object
      additionalProperties: false
      required: [type, duration_s]
      description: "hold the position (control position) or the force (control force, 0 N included: an unloaded granule's recovery moves the punch, the force stays) for duration_s; creep as the route says"
      properties:
        type: { type: string, const: hold }
        duration_s: { type: number, exclusiveMinimum: 0, maximum: 3600 }
        control: { type: string, enum: [position, force], default: position }
    CycleStep:
      type: object
      additionalProperties: false
      required: [type, count, steps]
      description: "repeat steps count times (cycles nest at most 3 deep)"
      properties:
        type: { type: string, const: cycle }
        count: { type: integer, minimum: 1, maximum: 10000 }
        steps: { type: array, minItems: 1, items: { $ref: "#/components/schemas/CompressionStep" } }
    RotateStep:
      type: object
      additionalProperties: false
      required: [type]
      description: "turn the granule between tests (a fresh contact on the next load)"
      properties:
        type: { type: string, const: rotate }
    ForceEnd:
      type: object
      additionalProperties: false
      required: [force_n]
      properties:
        force_n: { type: number, minimum: 0, maximum: 10000 }
    DisplacementEnd:
      type: object
      additionalProperties: false
      required: [displacement_m]
      properties:
        displacement_m: { type: number, minimum: 0, maximum: 0.05, description: "punch displacement, m" }
    BreakEnd:
      type: object
      additionalProperties: false
      required: [break]
      properties:
        break: { type: boolean, const: true, description: "until the break detection fires" }
    LoadEnd:
      description: "the end criterion of a load: a force, a displacement or the break"
      oneOf:
        - $ref: "#/components/schemas/ForceEnd"
        - $ref: "#/components/schemas/DisplacementEnd"
        - $ref: "#/components/schemas/BreakEnd"
    UnloadEnd:
      description: "the end criterion of an unload: a force or a displacement (never the break)"
      oneOf:
        - $ref: "#/components/schemas/ForceEnd"
        - $ref: "#/components/schemas/DisplacementEnd"
    CompressionRequest:
      examples:
        - { material: "zeolite_13x", diameter_m: 0.00168, breakage: { enabled: false }, program: { steps: [{ type: "cycle", count: 20, steps: [{ type: "load", speed_m_per_s: 2.0e-05, until: { force_n: 7 } }, { type: "unload", speed_m_per_s: 2.0e-05, until: { force_n: 0 } }] }] } }
      allOf:
        - if: { not: { required: [material] } }
          then: { required: [diameter_m, law] }
      type: object
      additionalProperties: false
      required: [program]
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6], description: "preset id (its compression law, d50, ρ and breakage force)" }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        plates: { type: string, enum: [steel, rigid], default: steel }
        machine: { $ref: "#/components/schemas/Machine" }
        breakage:
          type: object
          additionalProperties: false
          properties:
            enabled: { type: boolean, description: "default: true with a preset or a force_n. With breakage off and a preset, a force criterion of the program above the preset's breakage force (its mean + 3 standard deviations, Table 3) is refused at that criterion: the granule would have broken before it" }
            force_n: { type: number, exclusiveMinimum: 0, maximum: 10000, description: "default: drawn from the preset's mean and std (Table 3), seeded" }
            seed: { type: integer, minimum: 0, maximum: 18446744073709551615, default: 1, description: "a whole number 0 to 2^64 − 1" }
            fall_time_s: { type: number, minimum: 0, maximum: 1, default: 0.002, description: "at breakage the force falls linearly from F_B to the residual force over this time, s (0: at once); the break detection sees the fall sample by sample" }
            residual_fraction: { type: number, minimum: 0, maximum: 0.99, default: 0.02, description: "the force the fragments still carry after the fall, as a fraction of F_B; at or above 1 − drop_percent_of_peak/100 the break detection never fires and the punch runs on" }
        break_detection: { $ref: "#/components/schemas/BreakDetection" }
        program:
          type: object
          additionalProperties: false
          required: [steps]
          properties:
            pretest:
              type: object
              additionalProperties: false
              required: [speed_m_per_s, trigger_force_n]
              properties:
                speed_m_per_s: { type: number, minimum: 1.0e-9, maximum: 0.01 }
                trigger_force_n: { type: number, exclusiveMinimum: 0, maximum: 100 }
            steps: { type: array, minItems: 1, items: { $ref: "#/components/schemas/CompressionStep" } }
        svg: { type: boolean, default: false }
        granule: { type: string, enum: [drawn, mean], default: drawn, description: "which granule of the preset: drawn (its breakage force drawn from Table 3's mean and std, seeded by breakage.seed) or mean (the preset's mean breakage force; refused beside breakage.force_n). model.breakage_force_z says which granule the test is: (F_B − mean)/std" }
        cyclic_hardening:
          type: object
          additionalProperties: false
          description: "Eqs. 54–60: each reload after a full unload is elastic (Eq. 54, stiffness Eq. 55/60) up to the granule's yield force, then flows plastically so that cycle z adds s_pl,1/z^α at the amplitude; above every earlier maximum the virgin curve resumes (default: on when the preset gives α). model.cyclic_hardening reports α and s_pl,1 with their sources."
          properties:
            enabled: { type: boolean }
            alpha: { type: number, minimum: 0.1, maximum: 10, description: "saturation exponent of Eq. 57 (default: the preset's, 2.0 for the zeolites, 1.66 for sodium benzoate)" }
            first_cycle_plastic_displacement_m:
              type: number
              exclusiveMinimum: 0
              description: "s_pl,1, both contacts, m; below half the diameter. The first unloading of a fresh contact then ends at it (a straight line from the top). Default: the preset's (zeolite 13X: 22 µm, Fig. 27) when the diameter and the first force criterion are within 5 % of the paper's test (1.68 mm, 7 N), else the law's own first cycle."
    Machine:
      description: "the compression machine: sampling, the frame's stiffness in series with the granule, the force sensor's noise and resolution (seeded)"
      type: object
      additionalProperties: false
      properties:
        sampling_hz: { type: number, minimum: 1, maximum: 100000, default: 1000 }
        frame_stiffness_n_per_m: { type: number, minimum: 1, maximum: 1.0e+12, description: "the load frame's stiffness in series with the granule, N/m (testing machines: about 1e5 to 1e9)" }
        force_noise_n: { type: number, minimum: 0, maximum: 100, default: 0 }
        force_resolution_n: { type: number, minimum: 0, maximum: 10, default: 0 }
        seed: { type: integer, minimum: 0, maximum: 18446744073709551615, default: 1, description: "a whole number 0 to 2^64 − 1" }
        reversal_pause_s: { type: number, minimum: 0, maximum: 60, default: 0, description: "the punch stands still this long at each reversal from loading to unloading (the paper's machine needs about 10 s, Fig. 20); the granule creeps at the held position meanwhile (docs/PHYSICS.md §5.15), so the force relaxes after each peak. Default 0: an instant reversal" }
    BreakDetection:
      description: "breakage is detected when the force falls by drop_percent_of_peak % of its peak, once it has exceeded activation_force_n"
      type: object
      additionalProperties: false
      properties:
        drop_percent_of_peak: { type: number, exclusiveMinimum: 0, maximum: 100, default: 80 }
        activation_force_n: { type: number, minimum: 0, maximum: 10000, default: 0.1 }
    CompressionFitRequest:
      examples:
        - { diameter_m: 1.62e-3, density_kg_m3: 1150, family: "power_law_plastic_hertzian", saturation_alpha: 2.0, rows: [{ amplitude_n: 2.2, repeats: 5, loading_work_j: 14.7e-6, elastic_work_j: 4.8e-6 }, { amplitude_n: 5.2, repeats: 5, loading_work_j: 49.5e-6, elastic_work_j: 17.5e-6 }, { amplitude_n: 8.2, repeats: 5, loading_work_j: 80.7e-6, elastic_work_j: 29.0e-6 }, { amplitude_n: 11.2, repeats: 5, loading_work_j: 123.7e-6, elastic_work_j: 46.2e-6 }] }
      type: object
      additionalProperties: false
      required: [diameter_m, family]
      description: "the test once: as per-cycle rows, or as its curve (curve or csv, read and split into cycles as /api/v1/compression/analysis does; consecutive cycles within 3 % of one amplitude make one row, measured by its first cycle's W_L, W_el and plastic displacement; the rows found are echoed in rows_from_curve); up to 8 MiB"
      properties:
        diameter_m: { type: number, exclusiveMinimum: 0.000001, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000, default: 1000, description: "for the mass only" }
        curve: { type: object, description: "the cyclic test's samples, as CompressionAnalysisRequest's curve (displacement_m and force_n, or displacement and force in units)" }
        csv: { type: string, minLength: 1, description: "the cyclic test as CSV, as /api/v1/compression/analysis reads it" }
        units: { type: object, description: "as CompressionAnalysisRequest's units (displacement: m, mm, µm, um, nm; force: N, kN, mN, µN, uN)" }
        plates: { type: string, enum: [steel, rigid], default: steel, description: "the plates of the curve" }
        frame_compliance_m_per_n: { type: number, minimum: 0, maximum: 0.001, default: 0, description: "the frame's compliance of the curve, m/N" }
        family: { type: string, enum: [power_law_plastic, power_law_plastic_hertzian] }
        saturation_alpha: { type: number, minimum: 0.1, maximum: 10, description: "α of Eq. 57 for the repeats at an amplitude; absent: the repeats do not harden" }
        relative_uncertainty: { type: number, minimum: 0.0001, maximum: 1, default: 0.05, description: "of the works and displacements (residuals are log ratios over it)" }
        restitution_uncertainty: { type: number, minimum: 0.0001, maximum: 1, default: 0.01 }
        rows:
          type: array
          minItems: 1
          maxItems: 50
          description: "in the order run, at most 200 cycles in all and at least 4 measured values"
          items:
            type: object
            additionalProperties: false
            required: [amplitude_n]
            properties:
              amplitude_n: { type: number, exclusiveMinimum: 0, maximum: 10000 }
              repeats: { type: integer, minimum: 1, maximum: 50, default: 1 }
              loading_work_j: { type: number, exclusiveMinimum: 0, maximum: 1000 }
              elastic_work_j: { type: number, exclusiveMinimum: 0, maximum: 1000 }
              equivalent_restitution: { type: number, minimum: 0, maximum: 1 }
              plastic_displacement_m: { type: number, exclusiveMinimum: 0, maximum: 1000 }
    CompressionFit:
      type: object
      required: [law, parameters, residuals, quality, method, warnings]
      properties:
        law: { $ref: "#/components/schemas/Law" }
        parameters:
          type: array
          items:
            type: object
            required: [name, value, std]
            properties:
              name: { type: string }
              value: { type: number }
              std: { type: number }
        residuals: { type: array, items: { type: object } }
        quality:
          type: object
          required: [chi_square, observations, degrees_of_freedom, evaluations, max_evaluations, converged]
          properties:
            chi_square: { type: number }
            observations: { type: integer }
            degrees_of_freedom: { type: integer }
            reduced_chi_square: { type: [number, "null"] }
            evaluations: { type: integer }
            max_evaluations: { type: integer }
            converged: { type: boolean }
        method: { type: string }
        warnings: { type: array, items: { type: string } }
        rows_from_curve:
          type: [object, "null"]
          description: "with a curve: the rows found in it (amplitude, repeats, the first cycle's W_L, W_el, plastic displacement), the number of cycles and the analysis's warnings; null with rows"
    CompressionResponse:
      type: object
      required: [end_reason, end_detail, curve, events, cycles, summary, model_report, model, solver]
      properties:
        end_reason: { type: string, enum: [program_complete, break_detected, position_limit, aborted] }
        end_detail: { type: string }
        curve:
          type: object
          required: [time_s, displacement_m, force_n]
          properties:
            time_s: { type: array, items: { type: number } }
            displacement_m: { type: array, items: { type: number }, description: "punch displacement: granule (both contacts) and frame, m" }
            force_n: { type: array, items: { type: number }, description: "the sensor's reading" }
        events:
          type: array
          items:
            type: object
            required: [type, time_s, displacement_m, force_n, step_index]
            properties:
              type: { type: string, enum: [yield, reversal, unloaded, hold_start, hold_end, rotated, break, break_detected] }
              time_s: { type: number }
              displacement_m: { type: number }
              force_n: { type: number }
              step_index: { type: array, items: { type: integer } }
        cycles:
          type: array
          items:
            type: object
            required: [index, max_force_n, max_displacement_m, loading_work_j, elastic_work_j, dissipated_work_j, equivalent_restitution, plastic_displacement_m, accumulated_plastic_displacement_m]
            properties:
              index: { type: integer }
              max_force_n: { type: number }
              max_displacement_m: { type: number }
              max_contact_diameter_m: { type: [number, "null"], description: "diameter of each contact at the cycle's largest displacement, on the law's loading geometry (Eq. 34 for the plastic law); null for spring laws" }
              loading_work_j: { type: number }
              elastic_work_j: { type: number }
              dissipated_work_j: { type: number }
              equivalent_restitution: { type: number, description: "Eq. (61)" }
              plastic_displacement_m: { type: number }
              accumulated_plastic_displacement_m: { type: number }
              reload_stiffness_n_per_m: { type: [number, "null"], description: "Eqs. 55/60: the elastic stiffness at the start of a hardening reload, ¼E*√(d Σ_{i<z} s_pl,i) (N/m); null for first cycles" }
        warnings: { type: array, items: { type: string }, description: "how the result may be wrong (absent when there is nothing to say)" }
        results: { $ref: "#/components/schemas/SpecimenResults" }
        summary:
          type: object
          required: [max_force_n]
          properties:
            max_force_n: { type: number }
            yield_force_n: { type: [number, "null"] }
            yield_displacement_m: { type: [number, "null"] }
            breakage_force_n: { type: [number, "null"] }
            breakage_displacement_m: { type: [number, "null"] }
            breakage_contact_diameter_m: { type: [number, "null"], description: "diameter of each contact at breakage (Table 4's 2 r_k,pl)" }
            max_contact_diameter_m: { type: [number, "null"], description: "diameter of each contact at the test's largest displacement" }
            work_to_breakage_j: { type: [number, "null"] }
        model_report:
          type: array
          items:
            type: object
            required: [effect, estimate, included, reason]
            properties:
              effect: { type: string }
              estimate: { type: number }
              included: { type: boolean }
              reason: { type: string }
        model: { type: object }
        solver:
          type: object
          required: [wall_time_s, samples, method]
          properties:
            wall_time_s: { type: number }
            samples: { type: integer }
            method: { type: string }
        svg: { type: object }
    CompressionSeriesRequest:
      examples:
        - { material: "gamma_alumina", repeats: 10, program: { steps: [{ type: "load", until: { break: true } }] }, include_granules: true }
      type: object
      additionalProperties: false
      required: [material, program]
      properties:
        material: { type: string, enum: [gamma_alumina, zeolite_4a, zeolite_13x, sodium_benzoate_fine, sodium_benzoate_coarse, zeolite_13x_table6] }
        repeats: { type: integer, minimum: 1, maximum: 1000, default: 100 }
        seed: { type: integer, minimum: 0, maximum: 18446744073709551615, default: 1, description: "a whole number 0 to 2^64 − 1" }
        machine: { $ref: "#/components/schemas/Machine" }
        breakage:
          type: object
          additionalProperties: false
          properties:
            enabled: { type: boolean, default: true }
        break_detection: { $ref: "#/components/schemas/BreakDetection" }
        program:
          type: object
          additionalProperties: false
          required: [steps]
          properties:
            steps: { type: array, minItems: 1, items: { $ref: "#/components/schemas/CompressionStep" } }
        include_granules: { type: boolean, default: false }
        units: { type: string, enum: [si, lab], default: si, description: "units of the CSV of the specimens (Accept: text/csv): si, or lab (mm, µm, N, mJ, N/mm; the column names carry the unit). Lab units with a JSON answer are refused" }
    Statistic:
      type: object
      required: [mean, std, n]
      properties:
        mean: { type: number }
        std: { type: number }
        n: { type: integer }
    CompressionSeriesResponse:
      type: object
      required: [material, repeats, seed, statistics, variability, solver]
      properties:
        material: { type: string }
        repeats: { type: integer }
        seed: { type: integer }
        statistics:
          type: object
          additionalProperties: { $ref: "#/components/schemas/Statistic" }
        variability: { type: string }
        solver: { type: object }
        granules: { type: array, items: { $ref: "#/components/schemas/SeriesGranule" }, description: "each granule's own results (include_granules)" }
    SeriesGranule:
      type: object
      required: [index, diameter_m, breakage_force_n, end_reason, max_force_n, first_cycle_equivalent_restitution, first_cycle_plastic_displacement_m, work_to_breakage_j]
      properties:
        index: { type: integer, description: "1-based" }
        diameter_m: { type: number, description: "its diameter as drawn, m" }
        breakage_force_n: { type: [number, "null"], description: "its breakage force as drawn, N (null: breakage off)" }
        end_reason: { type: string, enum: [program_complete, break_detected, position_limit, aborted] }
        max_force_n: { type: number, description: "its largest force, N" }
        first_cycle_equivalent_restitution: { type: [number, "null"], description: "e_eq of its first cycle (Eq. 61)" }
        first_cycle_plastic_displacement_m: { type: [number, "null"], description: "plastic displacement of its first cycle, m" }
        work_to_breakage_j: { type: [number, "null"], description: "its work to breakage, J" }
        yield_force_n: { type: [number, "null"], description: "F_F of its model's yield point, N" }
        yield_displacement_m: { type: [number, "null"], description: "s_F, both contacts, m" }
        breakage_displacement_m: { type: [number, "null"], description: "s_B, both contacts, m (null: not broken)" }
        elastic_stiffness_n_per_m: { type: [number, "null"], description: "k_el,g: twice the slope of the rig's curve just below the yield point (the granule's stiffness, Table 3), N/m" }
        elastic_plastic_stiffness_n_per_m: { type: [number, "null"], description: "k_el-pl,g: twice the slope of the loading at 0.98 F_B, N/m" }
        area_coefficient_at_breakage: { type: [number, "null"], description: "κ_A at 0.98 s_B (Eq. 23)" }
        breakage_contact_diameter_m: { type: [number, "null"], description: "diameter of each contact at breakage, m" }
        cycles: { type: array, items: { $ref: "#/components/schemas/SpecimenCycle" }, description: "e_eq and s_pl of every cycle" }
    SpecimenCycle:
      type: object
      required: [equivalent_restitution, plastic_displacement_m]
      properties:
        equivalent_restitution: { type: number, description: "Eq. 61" }
        plastic_displacement_m: { type: number, description: "permanent displacement added in the cycle, m" }
    SpecimenResults:
      type: object
      description: "the specimen's results as a lab reports them (Table 3's columns): null where the test did not reach the value or the law has none"
      required: [breakage_force_n, breakage_displacement_m, yield_force_n, yield_displacement_m, work_to_breakage_j, elastic_stiffness_n_per_m, elastic_plastic_stiffness_n_per_m, area_coefficient_at_breakage, breakage_contact_diameter_m, cycles]
      properties:
        breakage_force_n: { type: [number, "null"], description: "F_B, N" }
        breakage_displacement_m: { type: [number, "null"], description: "s_B, both contacts, m" }
        yield_force_n: { type: [number, "null"], description: "F_F of the model's yield point, N" }
        yield_displacement_m: { type: [number, "null"], description: "s_F, both contacts, m" }
        work_to_breakage_j: { type: [number, "null"], description: "W_B, J" }
        elastic_stiffness_n_per_m: { type: [number, "null"], description: "k_el,g: twice the slope of the rig's curve just below the yield point, N/m" }
        elastic_plastic_stiffness_n_per_m: { type: [number, "null"], description: "k_el-pl,g: twice the slope of the loading at 0.98 F_B, N/m" }
        area_coefficient_at_breakage: { type: [number, "null"], description: "κ_A at 0.98 s_B (Eq. 23)" }
        breakage_contact_diameter_m: { type: [number, "null"], description: "diameter of each contact at breakage, m" }
        cycles: { type: array, items: { $ref: "#/components/schemas/SpecimenCycle" } }
    CompressionAnalysisRequest:
      examples:
        - { diameter_m: 0.0018, poisson_ratio: 0.25, curve: { displacement_m: [0.0, 1.0e-07, 2.0e-07, 3.0e-07, 4.0e-07, 5.0e-07, 6.0e-07, 7.0e-07, 8.0e-07, 9.0e-07, 1.0e-06, 1.1e-06, 1.2e-06, 1.3e-06, 1.4e-06, 1.5e-06, 1.6e-06, 1.7e-06, 1.8e-06, 1.9e-06, 2.0e-06, 2.1e-06, 2.2e-06, 2.3e-06, 2.4e-06, 2.5e-06, 2.6e-06, 2.7e-06, 2.8e-06, 2.9e-06, 3.0e-06, 3.1e-06, 3.2e-06, 3.3e-06, 3.4e-06, 3.5e-06, 3.6e-06, 3.7e-06, 3.8e-06, 3.9e-06, 4.0e-06, 4.1e-06, 4.2e-06, 4.3e-06, 4.4e-06, 4.5e-06, 4.6e-06, 4.7e-06, 4.8e-06, 4.9e-06], force_n: [0.0, 0.0316228, 0.0894427, 0.164317, 0.252982, 0.353553, 0.464758, 0.585662, 0.715542, 0.853815, 1.0, 1.15369, 1.31453, 1.48223, 1.6565, 1.83712, 2.02386, 2.21653, 2.41495, 2.61897, 2.82843, 3.04319, 3.26313, 3.48812, 3.71806, 3.95285, 4.19237, 4.43655, 4.6853, 4.93852, 5.19615, 5.45811, 5.72433, 5.99475, 6.26929, 6.5479, 6.83052, 7.11709, 7.40756, 7.70188, 8.0, 8.30187, 8.60744, 8.91667, 9.22952, 9.54594, 9.8659, 10.1894, 10.5163, 10.8466] } }
      type: object
      additionalProperties: false
      required: [diameter_m, poisson_ratio]
      description: "the curve once, as arrays (curve) or as CSV text (csv)"
      allOf:
        - if: { required: [curve] }
          then: { not: { required: [csv] } }
          else: { required: [csv] }
      properties:
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
        plates: { type: string, enum: [steel, rigid], default: steel }
        frame_compliance_m_per_n: { type: number, minimum: 0, maximum: 0.001, default: 0, description: "the machine frame's compliance in series, m/N: its deflection C·F is taken out of the displacement" }
        units:
          type: object
          additionalProperties: false
          description: "units of curve.displacement and curve.force, or of CSV columns that state none (a CSV column that states another unit is refused)"
          properties:
            displacement: { type: string, enum: [m, mm, "µm", um, nm], description: "µm with the micro sign; the Greek μ is read as the same unit" }
            force: { type: string, enum: [N, kN, mN, "µN", uN], description: "µN with the micro sign; the Greek μ is read as the same unit" }
        curve:
          type: object
          additionalProperties: false
          description: "samples of one test, in order, at least 10: displacement_m and force_n in m and N, or displacement and force in `units`; arrays of equal length"
          properties:
            time_s: { type: array, minItems: 10, maxItems: 2000000, items: { type: number } }
            displacement_m: { type: array, minItems: 10, maxItems: 2000000, items: { type: number } }
            force_n: { type: array, minItems: 10, maxItems: 2000000, items: { type: number } }
            displacement: { type: array, minItems: 10, maxItems: 2000000, items: { type: number } }
            force: { type: array, minItems: 10, maxItems: 2000000, items: { type: number } }
        csv: { type: string, minLength: 1, description: "the curve as a testing machine exports it: metadata lines, a header with a displacement and a force column, an optional units row, numbers with a decimal point or (with ';' or tab) a decimal comma" }
    Fitted:
      type: [object, "null"]
      required: [value, uncertainty]
      properties:
        value: { type: [number, "null"] }
        uncertainty: { type: [number, "null"] }
    CompressionAnalysis:
      type: object
      required: [contact_displacement_m, force_offset_n, effective_modulus_paper_pa, youngs_modulus_pa, standard_errors, cycles, noise, reversal_hysteresis_m, warnings, criteria, input]
      properties:
        contact_displacement_m: { $ref: "#/components/schemas/Fitted", description: "the contact point on the curve's displacement axis (after the frame's deflection is taken out), m; displacements below are from it" }
        force_offset_n: { $ref: "#/components/schemas/Fitted", description: "the force before contact (sensor offset), N; forces below are above it" }
        effective_modulus_paper_pa: { $ref: "#/components/schemas/Fitted" }
        youngs_modulus_pa: { $ref: "#/components/schemas/Fitted" }
        yield_displacement_m: { type: [number, "null"], description: "s_F, total of both contacts, from contact" }
        yield_force_n: { type: [number, "null"] }
        yield_pressure_eq26_pa: { type: [number, "null"] }
        yield_pressure_route_b_pa: { type: [number, "null"] }
        stiffness_elastic_n_per_m: { type: [number, "null"], description: "k_el,g = 3F_F/s_F (granule stiffness, Table 3)" }
        stiffness_elastic_plastic_n_per_m: { type: [number, "null"] }
        area_coefficient: { type: [number, "null"] }
        standard_errors:
          type: object
          description: "standard errors of the values given as bare numbers (null where the value is)"
          properties:
            yield_displacement_m: { type: [number, "null"] }
            yield_force_n: { type: [number, "null"] }
            stiffness_elastic_n_per_m: { type: [number, "null"] }
            stiffness_elastic_plastic_n_per_m: { type: [number, "null"] }
            yield_pressure_route_b_pa: { type: [number, "null"] }
            yield_pressure_eq26_pa: { type: [number, "null"] }
        cycles:
          type: array
          items:
            type: object
            required: [index, max_force_n, loading_work_j, elastic_work_j, equivalent_restitution, plastic_displacement_m]
            properties:
              index: { type: integer }
              max_force_n: { type: number }
              loading_work_j: { type: number }
              elastic_work_j: { type: number }
              equivalent_restitution: { type: number }
              residual_displacement_m: { $ref: "#/components/schemas/Fitted", description: "where the unloading (Eq. 54's shifted Hertz fitted) reaches zero force, from contact, m" }
              plastic_displacement_m: { type: number, description: "this cycle's residual displacement less the previous one's, m" }
              plastic_displacement_std_m: { type: [number, "null"] }
              unloading_stiffness_n_per_m: { $ref: "#/components/schemas/Fitted", description: "k_U, twice the slope at the start of the unloading (a power law fitted), N/m" }
        first_plastic_displacement_m: { $ref: "#/components/schemas/Fitted" }
        saturation_alpha: { $ref: "#/components/schemas/Fitted" }
        breakage_force_n: { type: [number, "null"] }
        breakage_displacement_m: { type: [number, "null"] }
        noise:
          type: object
          required: [force_n, displacement_m]
          properties:
            force_n: { type: number }
            displacement_m: { type: number }
        reversal_hysteresis_m: { type: number }
        warnings: { type: array, items: { type: string } }
        criteria: { type: array, items: { type: string } }
        input:
          type: object
          description: "what the reading found: format, units and, for CSV, the separator, decimal comma and the metadata lines skipped"
          properties:
            format: { type: string, enum: [arrays, csv] }
            separator: { type: string }
            decimal_comma: { type: boolean }
            units: { type: object }
            metadata: { type: array, items: { type: string } }
    Curves:
      type: object
      required: [time_s, overlap_m, force_n]
      properties:
        time_s: { type: array, items: { type: number }, description: "time since contact start, s; increasing, equally spaced for the integrators, not for energy_quadrature (see curve_points)" }
        overlap_m: { type: array, items: { type: number } }
        force_n: { type: array, items: { type: number } }
        tangential_force_n: { type: array, items: { type: number }, description: "force on the granule along the tangential impact velocity, N (negative: opposing it)" }
    SolverReport:
      type: object
      required: [method, method_reason, events, steps, rejected_steps, rhs_evaluations, wall_time_s, outcome, end_reason, warnings]
      properties:
        method: { type: string }
        rtol: { type: number }
        dt_s: { type: number }
        events: { type: boolean }
        steps: { type: integer, minimum: 0 }
        rejected_steps: { type: integer, minimum: 0 }
        rhs_evaluations: { type: integer, minimum: 0, description: "right-hand-side evaluations (integrators) or force and work evaluations (energy_quadrature)" }
        wall_time_s: { type: number, minimum: 0 }
        outcome: { type: string, enum: [ok, inaccurate, unstable] }
        end_reason: { type: string, enum: [separated, captured, step_limit, blow_up, step_too_small, time_limit] }
        method_reason: { type: string, description: "why this method ran (auto names its choice)" }
        omega_dt: { type: number }
        stability_bound: { type: number }
        warnings: { type: array, items: { type: string } }
    TangentialResult:
      type: object
      required: [rebound_angle_deg, angular_velocity_rad_per_s, tangential_rebound_velocity_m_per_s, sliding_throughout]
      properties:
        tangential_restitution: { type: number, description: "Eq. (45), e_t = v_t,R / v_t (centre velocities); absent for a normal impact of a spinning granule" }
        rebound_angle_deg: { type: number, description: "angle of the rebound velocity from the normal, degrees, positive in the direction of the tangential impact velocity" }
        angular_velocity_rad_per_s: { type: number }
        tangential_rebound_velocity_m_per_s: { type: number }
        sliding_throughout: { type: boolean }
    ImpactResponse:
      type: object
      required: [restitution, restitution_from_impulse, restitution_from_energies, contact_time_s, max_force_n, max_overlap_m, permanent_overlap_m, dissipated_energy_j, impact_energy_j, rebound_velocity_m_per_s, solver, model, model_report]
      properties:
        restitution: { type: number, description: "Eq. (44): rebound / impact normal velocity" }
        restitution_from_impulse: { type: number }
        restitution_from_energies: { type: number, description: "Eq. (43)" }
        contact_time_s: { type: number }
        max_force_n: { type: number }
        max_overlap_m: { type: number }
        permanent_overlap_m: { type: number }
        dissipated_energy_j: { type: number }
        impact_energy_j: { type: number }
        rebound_velocity_m_per_s: { type: number, description: "normal component of the velocity at separation, positive away from the target, m/s" }
        tangential: { $ref: "#/components/schemas/TangentialResult" }
        flight:
          type: object
          required: [approach, rebound]
          properties:
            approach: { $ref: "#/components/schemas/Trajectory" }
            rebound: { $ref: "#/components/schemas/Trajectory" }
        history_after:
          type: object
          description: "the contact's history after the impact (rate-independent laws), for a later load (prior_max_overlap_m)"
          required: [max_overlap_m, max_force_n, permanent_overlap_m]
          properties:
            max_overlap_m: { type: number }
            max_force_n: { type: number }
            permanent_overlap_m: { type: number }
        curve: { $ref: "#/components/schemas/Curves" }
        solver: { $ref: "#/components/schemas/SolverReport" }
        model_report: { $ref: "#/components/schemas/ModelReport" }
        svg:
          type: object
          required: [force_overlap, force_time]
          properties:
            force_overlap: { type: string }
            force_time: { type: string }
        model:
          type: object
          required: [law, parameter_route, target, target_compliance, effective_mass_kg, diameter_m, density_kg_m3, velocity_m_per_s, angle_deg, spin_rad_per_s]
          properties:
            material: { type: [string, "null"] }
            law: { $ref: "#/components/schemas/LawEcho" }
            parameter_route: { type: string, description: "where the law's parameters came from (route B/C of docs/PHYSICS.md §2, given, preset)" }
            target: { type: string }
            target_compliance: { type: string, description: "whether the target's compliance entered E* (laws with direct stiffnesses ignore it)" }
            spin_rad_per_s: { type: number }
            effective_mass_kg: { type: number }
            diameter_m: { type: number }
            density_kg_m3: { type: number }
            velocity_m_per_s: { type: number }
            angle_deg: { type: number }
    WorkPrecisionRequest:
      examples:
        - { scene: "hertz", methods: ["dop853", "rk4"], tolerances: [1.0e-06], steps_per_contact: [200], repeats: 1 }
      type: object
      additionalProperties: false
      required: [scene]
      properties:
        scene: { type: string, enum: [hertz, kelvin_voigt, walton_braun, thornton, elastic_plastic] }
        methods: { type: array, items: { type: string, enum: [energy_quadrature, euler, symplectic_euler, verlet, rk4, dopri5, dop853, implicit_midpoint] }, minItems: 1, description: "default: every integrator and energy_quadrature where the scene allows it" }
        tolerances: { type: array, items: { type: number, minimum: 1.0e-14, maximum: 0.1 } }
        steps_per_contact: { type: array, items: { type: number, minimum: 1, maximum: 100000 } }
        events: { type: boolean, default: true }
        repeats: { type: integer, minimum: 1, maximum: 10, default: 3 }
        svg: { type: boolean, default: false }
    WorkPrecisionResponse:
      type: object
      required: [scene, description, reference, points, complete]
      properties:
        scene: { type: string }
        description: { type: string, description: "the scene: material, law, velocity, target" }
        complete: { type: boolean }
        reference:
          type: object
          required: [restitution, source]
          properties:
            restitution: { type: number }
            contact_time_s: { type: [number, "null"] }
            source: { type: string }
        points:
          type: array
          items:
            type: object
            required: [method, restitution_error, error, rhs_evaluations, steps, wall_time_s, outcome]
            properties:
              method: { type: string }
              rtol: { type: [number, "null"] }
              steps_per_contact: { type: [number, "null"] }
              quadrature_points: { type: [integer, "null"] }
              dt_s: { type: [number, "null"] }
              restitution_error: { type: number }
              contact_time_error: { type: [number, "null"] }
              error: { type: number }
              rhs_evaluations: { type: integer }
              steps: { type: integer }
              wall_time_s: { type: number }
              outcome: { type: string, enum: [ok, inaccurate, unstable] }
        svg: { type: string }
