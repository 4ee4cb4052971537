-- wrk script for scripts/loadtest: POSTs real frames (from `vclight bench deploy
-- --frames-out`) to /v1/decide. Each wrk thread drives its own K intersections, each
-- seeing a frame every 20 simulated seconds, so every answer is a full model decision
-- (the running 15 s green + 3 s yellow has ended) and the service's state stays bounded.
local frames = {}
local K = 1000
local n = 0
local threads = 0

function setup(thread)
  thread:set("tid", threads)
  threads = threads + 1
end

function init(args)
  for line in io.lines(os.getenv("FRAMES")) do
    local a, b = line:find("@ID@", 1, true)
    local rest = line:sub(b + 1)
    local c, d = rest:find("12345.0", 1, true)
    table.insert(frames, { line:sub(1, a - 1), rest:sub(1, c - 1), rest:sub(d + 1) })
  end
  wrk.method = "POST"
  wrk.headers["Content-Type"] = "application/json"
end

function request()
  local f = frames[(n % #frames) + 1]
  local id = "w" .. tid .. "-" .. (n % K)
  local t = 20 * math.floor(n / K)
  n = n + 1
  return wrk.format(nil, "/v1/decide", nil, f[1] .. id .. f[2] .. t .. ".0" .. f[3])
end
