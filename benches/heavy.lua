-- wrk script: POST /api/v1/work-precision, a sweep of 5 million implicit_midpoint steps
-- (about 0.6 s of computing alone): the heavy request of the shedding benchmark.
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"scene":"hertz","methods":["implicit_midpoint"],"steps_per_contact":[100000,100000,100000,100000,100000],"repeats":10}'

done = function(summary, latency, requests)
  io.write(string.format("RESULT rps=%.0f p50_us=%d p99_us=%d requests=%d non2xx=%d\n",
    summary.requests / (summary.duration / 1e6), latency:percentile(50), latency:percentile(99), summary.requests, summary.errors.status))
end
