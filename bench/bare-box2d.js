// The baseline for the adapter-overhead benchmark: the same creature, the
// same controller and the same per-step work as lib/simulation/simulate.js, written
// straight against box2d-wasm with no adapter in between. Kept deliberately
// independent of adapters/box2d-wasm.js so that it measures that adapter.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { createController } from '../lib/controllers/open-loop/controller.js';
import { motorTorques } from '../lib/simulation/simulate.js';

const require = createRequire(import.meta.url);

export async function loadBox2D() {
  const factory = require('box2d-wasm/dist/umd/Box2D.js');
  return factory({ wasmBinary: readFileSync(require.resolve('box2d-wasm/dist/umd/Box2D.wasm')) });
}

/**
 * Runs one chromosome for exactly `steps` steps; returns the head's start and end x.
 * @param {any} b2  the box2d-wasm module
 */
export function bareEvaluate(b2, model, chromosome, steps, { motorStrength, timeStep = 1 / 60 }) {
  const controller = createController(chromosome);
  const g = new b2.b2Vec2(model.world.gravity[0], model.world.gravity[1]);
  const world = new b2.b2World(g);
  b2.destroy(g);
  const fixture = (body, shape, density, friction, group) => {
    const fd = new b2.b2FixtureDef();
    fd.set_shape(shape); fd.set_density(density); fd.set_friction(friction);
    const f = fd.get_filter(); f.set_groupIndex(group); fd.set_filter(f);
    body.CreateFixture(fd);
    b2.destroy(fd);
  };
  const dynamic = (x, y, angle, shape, density, friction) => {
    const bd = new b2.b2BodyDef();
    bd.set_type(b2.b2_dynamicBody);
    const p = new b2.b2Vec2(x, y);
    bd.set_position(p); bd.set_angle(angle); bd.set_allowSleep(false);
    const body = world.CreateBody(bd);
    b2.destroy(p); b2.destroy(bd);
    fixture(body, shape, density, friction, -1);
    b2.destroy(shape);
    return body;
  };
  const gbd = new b2.b2BodyDef();
  const ground = world.CreateBody(gbd);
  b2.destroy(gbd);
  const edge = new b2.b2EdgeShape();
  const e1 = new b2.b2Vec2(-1e4, 0), e2 = new b2.b2Vec2(1e4, 0);
  edge.SetTwoSided(e1, e2);
  fixture(ground, edge, 0, model.world.groundFriction, 0);
  b2.destroy(e1); b2.destroy(e2); b2.destroy(edge);

  const bodies = model.bones.map((bone) => {
    const s = new b2.b2PolygonShape();
    s.SetAsBox(bone.halfLength, bone.halfWidth);
    return dynamic(bone.x, bone.y, bone.angle, s, bone.density, bone.friction);
  });
  const hs = new b2.b2CircleShape();
  hs.set_m_radius(model.head.radius);
  const head = dynamic(model.head.x, model.head.y, 0, hs, model.head.density, model.head.friction);
  const torques = motorTorques(model, motorStrength);
  const joint = (a, b, x, y, lower, upper, motor, torque) => {
    const jd = new b2.b2RevoluteJointDef();
    const anchor = new b2.b2Vec2(x, y);
    jd.Initialize(a, b, anchor);
    jd.set_enableLimit(true); jd.set_lowerAngle(lower); jd.set_upperAngle(upper);
    jd.set_enableMotor(motor); jd.set_maxMotorTorque(torque); jd.set_motorSpeed(0);
    const j = b2.castObject(world.CreateJoint(jd), b2.b2RevoluteJoint);
    b2.destroy(anchor); b2.destroy(jd);
    return j;
  };
  const joints = model.joints.map((j, k) => joint(bodies[j.parent], bodies[j.child], j.x, j.y,
    controller.lower[k], controller.upper[k], true, torques[k]));
  joint(bodies[0], head, model.head.x, model.head.y, 0, 0, false, 0);

  const headPos = head.GetPosition();
  const x0 = headPos.get_x(); // float32 in the engine: 0.4 reads back as 0.4000000059604645
  const groundPtr = b2.getPointer(ground);
  let touched = false;
  for (let s = 0; s < steps; s++) {
    for (let k = 0; k < joints.length; k++) {
      const j = joints[k];
      j.SetMotorSpeed(controller.update(k, j.GetJointAngle(), j.GetJointSpeed()));
    }
    world.Step(timeStep, 8, 3);
    headPos.get_x(); headPos.get_y(); head.GetAngle();
    for (let e = head.GetContactList(); b2.getPointer(e) !== 0; e = e.get_next()) {
      if (e.get_contact().IsTouching() && b2.getPointer(e.get_other()) === groundPtr) touched = true;
    }
  }
  const x = headPos.get_x();
  b2.destroy(world);
  return { x0, x, touched };
}
