// A real roslibjs (npm roslib 2.x) client of the SlingDrone feed, run by
// tests/integration/test_feed_roslibjs.py:  node feed_client.mjs URL TOKEN MESSAGES
// Receives MESSAGES state messages (and the trajectories alongside), calls the services,
// publishes a hand pose, then prints one JSON line with everything it saw and exits.
// In Node 20 roslib opens the socket with its `ws` dependency (no global WebSocket).
import { Ros, Topic, Service } from "roslib";

const [url, token, wanted] = [process.argv[2], process.argv[3], Number(process.argv[4])];
const seen = { state: [], trajectory: [], modes: [], calls: {} };
const stampOf = (m) => [m.header.stamp.sec, m.header.stamp.nanosec];

const ros = new Ros({ url });
ros.on("error", (e) => fail(`connection error: ${e?.message ?? e}`));

function fail(why) {
  console.error(why);
  process.exit(1);
}

function call(name, args) {
  const service = new Service({ ros, name, serviceType: "std_srvs/Trigger" });
  return new Promise((resolve) => {
    service.callService(args, (values) => resolve({ result: true, values }),
      (values) => resolve({ result: false, values }));
  });
}

async function exercise() {
  seen.calls.estop = await call("/slingdrone/emergency_stop", {});
  seen.calls.takeoff_no_token = await call("/slingdrone/takeoff", {});
  seen.calls.takeoff_bad_token = await call("/slingdrone/takeoff", { token: token + "x" });
  seen.calls.takeoff = await call("/slingdrone/takeoff", { token });
  seen.calls.set_mode = await call("/slingdrone/set_mode", { token, mode: "ball", enabled: true });
  seen.calls.unknown = await call("/slingdrone/self_destruct", { token });
  const hand = new Topic({ ros, name: "/slingdrone/hand/pose", messageType: "geometry_msgs/PoseStamped" });
  hand.publish({
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "world" },
    pose: { position: { x: 0.25, y: -0.5, z: 1.25 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
  });
  // A service round trip after the publish proves the server has handled the publish too.
  seen.calls.land = await call("/slingdrone/land", { token });
  console.log(JSON.stringify(seen));
  ros.close();
  process.exit(0);
}

const state = new Topic({ ros, name: "/slingdrone/state", messageType: "slingdrone_msgs/State" });
const path = new Topic({ ros, name: "/slingdrone/trajectory", messageType: "nav_msgs/Path" });
path.subscribe((p) => seen.trajectory.push(stampOf(p)));
state.subscribe((s) => {
  seen.state.push(stampOf(s));
  seen.modes.push(s.mode);
  if (seen.state.length === wanted) {
    state.unsubscribe();
    path.unsubscribe();
    exercise().catch((e) => fail(String(e)));
  }
});
setTimeout(() => fail("timed out"), 60_000).unref();
