-- wrk script: POST /api/v1/impact, default Hertz case with 200 curve points.
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"material": "gamma_alumina", "law": {"type": "hertz"}, "velocity_m_per_s": 2.0, "curve_points": 200}'

done = function(summary, latency, requests)
  local errors = summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.status + summary.errors.timeout
  io.write(string.format("RESULT rps=%.0f p50_us=%d p99_us=%d requests=%d errors=%d\n",
    summary.requests / (summary.duration / 1e6), latency:percentile(50), latency:percentile(99), summary.requests, errors))
end
