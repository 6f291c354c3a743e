// roslibjs (npm roslib) against a running `slingdrone demo`: node demo_client.mjs URL TOKEN
// Measures the state/trajectory rate in the demo's own time (header stamps), then lands,
// takes off with the token, and e-stops without one, waiting for each mode on /slingdrone/state.
// Prints one JSON line with what it saw.
import { Ros, Topic, Service } from "roslib";

const [url, token] = [process.argv[2], process.argv[3]];
const WANTED = 90;
const stamps = { state: [], trajectory: [] };
const seen = { calls: {}, modes: [] };
let lastMode = "";
const waiters = [];

const ros = new Ros({ url });
ros.on("error", (e) => fail(`connection error: ${e?.message ?? e}`));
setTimeout(() => fail("timed out"), 100_000).unref();

function fail(why) {
  console.error(why);
  process.exit(1);
}

const seconds = (m) => m.header.stamp.sec + m.header.stamp.nanosec * 1e-9;
const rate = (ts) => (ts.length - 1) / (ts[ts.length - 1] - ts[0]);

function call(name, args) {
  const service = new Service({ ros, name, serviceType: "std_srvs/Trigger" });
  return new Promise((resolve) => {
    service.callService(args, (values) => resolve({ result: true, values }),
      (values) => resolve({ result: false, values }));
  });
}

function modeIn(modes) {
  return new Promise((resolve) => {
    if (modes.includes(lastMode)) resolve();
    else waiters.push({ modes, resolve });
  });
}

const state = new Topic({ ros, name: "/slingdrone/state", messageType: "slingdrone_msgs/State" });
const path = new Topic({ ros, name: "/slingdrone/trajectory", messageType: "nav_msgs/Path" });
path.subscribe((p) => stamps.trajectory.push(seconds(p)));
state.subscribe((s) => {
  stamps.state.push(seconds(s));
  if (s.mode !== lastMode) seen.modes.push(s.mode);
  lastMode = s.mode;
  for (const w of waiters.splice(0)) {
    if (w.modes.includes(lastMode)) w.resolve();
    else waiters.push(w);
  }
});

async function exercise() {
  while (stamps.state.length < WANTED || stamps.trajectory.length < WANTED) {
    await new Promise((r) => setTimeout(r, 50));
  }
  seen.state_rate_hz = rate(stamps.state.slice(0, WANTED));
  seen.trajectory_rate_hz = rate(stamps.trajectory.slice(0, WANTED));
  seen.calls.takeoff_no_token = await call("/slingdrone/takeoff", {});
  await modeIn(["HOVER", "SLINGSHOT"]);
  seen.calls.land = await call("/slingdrone/land", { token });
  await modeIn(["IDLE"]);
  seen.calls.takeoff = await call("/slingdrone/takeoff", { token });
  await modeIn(["TAKEOFF", "HOVER"]);
  seen.calls.estop = await call("/slingdrone/emergency_stop", {});
  await modeIn(["ESTOP"]);
  console.log(JSON.stringify(seen));
  ros.close();
  process.exit(0);
}

exercise().catch((e) => fail(String(e)));
