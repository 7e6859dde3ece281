"""granulab from Python through the client generated from its OpenAPI document.

    openapi-python-client generate --url http://127.0.0.1:8080/openapi.json --meta setup
    pip install ./granulab-client
    python examples/client_quickstart.py [http://127.0.0.1:8080]

An impact, a compression test to breakage of ten granules with each granule's results,
a drop series against Table 7 and a LAMMPS export: the numbers a user reads. Every
request is the generated client's own types; a refused request prints the problem.
"""

import sys

from granulab_client import Client
from granulab_client.api.default import compression_series, dem_export, drop_series, impact
from granulab_client.models import (
    AntonyukTomasElasticPlastic,
    BreakEnd,
    CompressionSeriesRequest,
    CompressionSeriesRequestMaterial,
    CompressionSeriesRequestProgram,
    DemExportRequest,
    DemExportRequestCode,
    DemExportRequestMaterial,
    DemExportRequestModel,
    DropSeriesRequest,
    DropSeriesRequestMaterial,
    ImpactRequest,
    ImpactRequestMaterial,
    LoadStep,
    Problem,
)


def answer(response):
    """The parsed answer, or the problem's fields and messages and an exit."""
    if isinstance(response, Problem) or response is None:
        errors = [] if response is None else response.errors
        sys.exit("refused: " + "; ".join(f"{e.field}: {e.message}" for e in errors))
    return response


def main(base):
    client = Client(base_url=base, timeout=120)

    # 1. one impact: γ-Al2O3 with the Antonyuk–Tomas elastic-plastic law at 5 m/s
    r = answer(impact.sync(client=client, body=ImpactRequest(
        material=ImpactRequestMaterial.GAMMA_ALUMINA,
        law=AntonyukTomasElasticPlastic(type_="elastic_plastic"),
        velocity_m_per_s=5.0,
    )))
    print(f"impact at 5 m/s: e = {r.restitution:.4f}, t_c = {r.contact_time_s * 1e6:.3f} us, "
          f"F_max = {r.max_force_n:.2f} N, permanent overlap {r.permanent_overlap_m * 1e6:.3f} um")

    # 2. ten γ-Al2O3 granules compressed to breakage, each granule's results
    s = answer(compression_series.sync(client=client, body=CompressionSeriesRequest(
        material=CompressionSeriesRequestMaterial.GAMMA_ALUMINA,
        repeats=10,
        program=CompressionSeriesRequestProgram(steps=[LoadStep(type_="load", until=BreakEnd(break_=True))]),
        include_granules=True,
    )))
    for g in s.granules:
        print(f"  granule {g.index:2d}: d = {g.diameter_m * 1e3:.3f} mm, broke at {g.max_force_n:.2f} N "
              f"({g.end_reason.value}), work to breakage {g.work_to_breakage_j * 1e3:.3f} mJ")
    f_b = s.statistics["breakage_force_n"]
    print(f"compression series: breakage force {f_b.mean:.2f} ± {f_b.std:.2f} N over {f_b.n} granules")

    # 3. drops of γ-Al2O3 from 0.3 m until 50 valid rebounds (Table 7)
    d = answer(drop_series.sync(client=client, body=DropSeriesRequest(
        material=DropSeriesRequestMaterial.GAMMA_ALUMINA, height_m=0.3, valid_drops=50,
    )))
    e_n = d.restitution_normal
    print(f"drop series: e_n = {e_n.mean:.3f} ± {e_n.std:.3f} from {d.valid_drops} valid of {d.drops} drops "
          f"(valid fraction {d.valid_fraction:.2f}; {d.end_reason.value})")

    # 4. the same granule as a LAMMPS Hertz–Tsuji contact, checked at 2 m/s, used 1–5 m/s
    x = answer(dem_export.sync(client=client, body=DemExportRequest(
        material=DemExportRequestMaterial.GAMMA_ALUMINA,
        code=DemExportRequestCode.LAMMPS,
        model=DemExportRequestModel.HERTZ_TSUJI,
        velocities_m_per_s=[2.0, 1.0, 3.0, 4.0, 5.0],
    )))
    print(f"LAMMPS {x.model}: timestep {x.timestep_s:.3e} s; check with `{x.check.command}`")
    for p in x.parameters:
        print(f"  {p.name} = {p.value:.6g} {p.unit}")
    for p in x.predicted:
        print(f"  at {p.velocity_m_per_s:.0f} m/s LAMMPS gives e = {p.restitution:.4f}, t_c = {p.contact_time_s * 1e6:.3f} us")
    for w in x.warnings:
        print("  warning:", w)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8080")
