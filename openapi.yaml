openapi: 3.1.0
info:
  title: granulab
  version: 0.1.0
  description: |
    A virtual testing machine for single granules (Antonyuk et al., Granular Matter 12
    (2010) 15–47). SI units everywhere; where a unit could be guessed wrong it is in the
    field name (`diameter_m`, `velocity_m_per_s`). Forces are compressive positive. The
    paper's effective modulus E* carries the factor 2 of Eq. (4) (`effective_modulus_paper_pa`);
    the usual Hertz modulus is `effective_modulus_usual_pa`.

    Every error is `application/problem+json` (`Problem`) with the offending fields as
    JSON pointers and messages that name the value and the allowed range.
servers:
  - url: http://127.0.0.1:8080
paths:
  /healthz:
    get:
      summary: Liveness
      responses:
        "200":
          description: The server is up.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Health" }
  /openapi.yaml:
    get:
      summary: This document
      responses:
        "200":
          description: OpenAPI 3.1 document.
          content:
            application/yaml:
              schema: { type: string }
  /:
    get:
      summary: The web page
      responses:
        "200":
          description: HTML page.
          content:
            text/html:
              schema: { type: string }
  /static/{file}:
    get:
      summary: Files of the web page (app.js, style.css, index.html)
      parameters:
        - { name: file, in: path, required: true, schema: { type: string } }
      responses:
        "200":
          description: The file.
          content:
            text/javascript: { schema: { type: string } }
            text/css: { schema: { type: string } }
            text/html: { schema: { type: string } }
        "404":
          description: No such file.
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
  /api/v1/materials:
    get:
      summary: The material presets with values, standard deviations and sources
      responses:
        "200":
          description: Presets, the steel target and air.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/MaterialList" }
  /api/v1/materials/{id}:
    get:
      summary: One preset
      parameters:
        - name: id
          in: path
          required: true
          schema:
            type: string
            examples: [gamma-alumina, zeolite-4a, zeolite-13x, sodium-benzoate-fine, sodium-benzoate-coarse]
      responses:
        "200":
          description: The preset.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Material" }
        "404":
          description: Unknown id.
          content:
            application/problem+json:
              schema: { $ref: "#/components/schemas/Problem" }
  /api/v1/models:
    get:
      summary: Every contact law and integrator with parameters, units, defaults and equation numbers
      responses:
        "200":
          description: The catalogue.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Models" }
  /api/v1/impact:
    post:
      summary: One impact from the engine
      description: |
        With `Accept: text/csv` the sampled curve (`time_s,overlap_m,force_n`, plus
        `tangential_force_n` for oblique impacts); with `Accept: image/svg+xml` a chart
        (`?chart=force-overlap`, the default, or `force-time`).
      parameters:
        - name: chart
          in: query
          required: false
          schema: { type: string, enum: [force-overlap, force-time] }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/ImpactRequest" }
      responses:
        "200":
          description: The impact.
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
      summary: A work-precision sweep (methods × tolerances or steps) on a chart scene
      description: "With `Accept: image/svg+xml` the chart itself; `svg: true` in the body adds it to the JSON."
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/WorkPrecisionRequest" }
      responses:
        "200":
          description: The points of the chart.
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
components:
  responses:
    Problem:
      description: The request was refused; the body names the fields.
      content:
        application/problem+json:
          schema: { $ref: "#/components/schemas/Problem" }
  schemas:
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
              message: { type: string, description: value and allowed range }
    Health:
      type: object
      required: [status, version]
      properties:
        status: { const: ok }
        version: { type: string }
    Parameter:
      type: object
      description: A value in SI units with its standard deviation and its source.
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
        method: { type: string, description: how the value was obtained }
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
        yield_displacement: { oneOf: [{ $ref: "#/components/schemas/Parameter" }, { type: "null" }], description: total of both contacts, m }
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
      required: [laws, integrators, tangential, conventions]
      properties:
        laws:
          type: array
          items:
            type: object
            required: [type, equations, parameters]
            properties:
              type: { type: string }
              equations: { type: string }
              parameters: { type: array, items: { $ref: "#/components/schemas/ModelParameter" } }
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
      type: object
      description: |
        A normal force law: `type` and that law's parameters (SI). Elastic constants are
        the granule's own (E1, ν1) and default to the preset's; the engine combines them
        with the target by Eq. (4). Which parameters each law takes is listed by
        `GET /api/v1/models`; others are refused.
      required: [type]
      additionalProperties: false
      properties:
        type: { type: string, enum: [hertz, elastic-plastic, plastic, elastic-perfectly-plastic, walton-braun, thornton, kelvin-voigt, maxwell, hertz-damped] }
        youngs_modulus_pa: { type: number, exclusiveMinimum: 0 }
        poisson_ratio: { type: number, minimum: 0, exclusiveMaximum: 0.5 }
        yield_pressure_pa: { type: number, exclusiveMinimum: 0 }
        unloading: { type: string, enum: [hertzian, linear, rigid] }
        unloading_stiffness_n_per_m: { type: number, exclusiveMinimum: 0 }
        loading_stiffness_n_per_m: { type: number, exclusiveMinimum: 0 }
        unloading_slope_per_m: { type: number, minimum: 0 }
        stiffness_n_per_m: { type: number, exclusiveMinimum: 0 }
        damping_n_s_per_m: { type: number, minimum: 0 }
        dissipation_time_s: { type: number, minimum: 0 }
        contact_end: { type: string, enum: [zero-overlap, zero-force] }
    LawEcho:
      type: object
      description: A law with the effective constants it was built with.
      required: [type]
      properties:
        type: { type: string }
    Target:
      oneOf:
        - { type: string, enum: [rigid, steel], description: "steel: the library's plate (E = 210 GPa, ν = 0.25)" }
        - type: object
          additionalProperties: false
          required: [youngs_modulus_pa, poisson_ratio]
          description: An elastic wall, or a second granule when diameter_m is given (Eqs. 5, 14).
          properties:
            youngs_modulus_pa: { type: number, exclusiveMinimum: 0 }
            poisson_ratio: { type: number, minimum: 0, maximum: 0.4999 }
            density_kg_m3: { type: number, exclusiveMinimum: 1 }
            diameter_m: { type: number, exclusiveMinimum: 0, maximum: 0.1 }
    Solver:
      type: object
      additionalProperties: false
      properties:
        method: { type: string, enum: [euler, symplectic-euler, verlet, rk4, dopri5, dop853, implicit-midpoint], default: dop853 }
        rtol: { type: number, minimum: 1.0e-14, maximum: 0.1, default: 1.0e-8, description: target relative accuracy of e and t_c (adaptive methods) }
        dt_s: { type: number, exclusiveMinimum: 0, description: "fixed step, s (default: estimated contact time / 100); refused beyond the stability bound unless on_unstable = run, and beyond 2e6 steps" }
        events: { type: boolean, default: true }
        on_unstable: { type: string, enum: [refuse, run], default: refuse }
    ImpactRequest:
      type: object
      additionalProperties: false
      properties:
        material: { type: string, description: preset id that fills defaults }
        diameter_m: { type: number, exclusiveMinimum: 1.0e-6, maximum: 0.1 }
        density_kg_m3: { type: number, exclusiveMinimum: 1, maximum: 30000 }
        law: { $ref: "#/components/schemas/Law" }
        target: { $ref: "#/components/schemas/Target" }
        velocity_m_per_s: { type: number, exclusiveMinimum: 0, maximum: 100, default: 2 }
        angle_deg: { type: number, minimum: 0, maximum: 89.9, default: 0 }
        tangential:
          type: object
          additionalProperties: false
          required: [friction_coefficient]
          properties:
            friction_coefficient: { type: number, minimum: 0, maximum: 2 }
            stiffness_ratio: { type: number, exclusiveMinimum: 0, maximum: 10 }
        solver: { $ref: "#/components/schemas/Solver" }
        curve_points: { type: integer, minimum: 0, maximum: 10000, default: 200 }
    Curves:
      type: object
      required: [time_s, overlap_m, force_n]
      properties:
        time_s: { type: array, items: { type: number } }
        overlap_m: { type: array, items: { type: number } }
        force_n: { type: array, items: { type: number } }
        tangential_force_n: { type: array, items: { type: number } }
    SolverReport:
      type: object
      required: [method, events, steps, rejected_steps, rhs_evaluations, wall_time_s, outcome, end_reason, warnings]
      properties:
        method: { type: string }
        rtol: { type: number }
        dt_s: { type: number }
        events: { type: boolean }
        steps: { type: integer, minimum: 0 }
        rejected_steps: { type: integer, minimum: 0 }
        rhs_evaluations: { type: integer, minimum: 0 }
        wall_time_s: { type: number, minimum: 0 }
        outcome: { type: string, enum: [ok, inaccurate, unstable] }
        end_reason: { type: string, enum: [separated, captured, step-limit, blow-up] }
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
      required: [restitution, restitution_from_impulse, restitution_from_energies, contact_time_s, max_force_n, max_overlap_m, permanent_overlap_m, dissipated_energy_j, impact_energy_j, rebound_velocity_m_per_s, solver, model]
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
        rebound_velocity_m_per_s: { type: number }
        tangential: { $ref: "#/components/schemas/TangentialResult" }
        curve: { $ref: "#/components/schemas/Curves" }
        solver: { $ref: "#/components/schemas/SolverReport" }
        model:
          type: object
          required: [law, target, effective_mass_kg, diameter_m, density_kg_m3, velocity_m_per_s, angle_deg]
          properties:
            material: { type: [string, "null"] }
            law: { $ref: "#/components/schemas/LawEcho" }
            target: { type: string }
            effective_mass_kg: { type: number }
            diameter_m: { type: number }
            density_kg_m3: { type: number }
            velocity_m_per_s: { type: number }
            angle_deg: { type: number }
    WorkPrecisionRequest:
      type: object
      additionalProperties: false
      required: [scene]
      properties:
        scene: { type: string, enum: [hertz, kelvin-voigt, walton-braun, thornton, elastic-plastic] }
        methods: { type: array, items: { type: string }, minItems: 1 }
        tolerances: { type: array, items: { type: number, minimum: 1.0e-14, maximum: 0.1 } }
        steps_per_contact: { type: array, items: { type: number, minimum: 1, maximum: 100000 } }
        events: { type: boolean, default: true }
        repeats: { type: integer, minimum: 1, maximum: 10, default: 3 }
        svg: { type: boolean, default: false }
    WorkPrecisionResponse:
      type: object
      required: [scene, reference, points]
      properties:
        scene: { type: string }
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
              dt_s: { type: [number, "null"] }
              restitution_error: { type: number }
              contact_time_error: { type: [number, "null"] }
              error: { type: number }
              rhs_evaluations: { type: integer }
              steps: { type: integer }
              wall_time_s: { type: number }
              outcome: { type: string, enum: [ok, inaccurate, unstable] }
        svg: { type: string }
