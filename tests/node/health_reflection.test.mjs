// Checks every Vantage server from outside the C++ code base, with grpc-js: grpc.health.v1 Check answers SERVING
// and server reflection (v1alpha, what gRPC 1.51 serves) lists the server's Vantage services.
// VANTAGE_SERVERS names the servers to check: "mission=127.0.0.1:50060,registration=127.0.0.1:50061,...".
import assert from 'node:assert/strict';
import { test } from 'node:test';
import * as grpc from '@grpc/grpc-js';
import { GrpcReflection } from 'grpc-js-reflection-client';

const expectedServices = {
  mission: ['vantage.v1.RobotGateway', 'vantage.v1.Fleet'],
  registration: ['vantage.v1.Registration'],
  nbv: ['vantage.v1.Planner'],
  'thermal-model': ['vantage.v1.ThermalModel'],
};

// grpc.health.v1 messages are tiny; encoding them by hand keeps this client free of generated code.
// HealthCheckRequest { string service = 1; }  HealthCheckResponse { ServingStatus status = 1; }  SERVING = 1.
const healthCheck = {
  path: '/grpc.health.v1.Health/Check',
  requestStream: false,
  responseStream: false,
  requestSerialize: (service) => {
    const name = Buffer.from(service, 'utf8');
    return name.length === 0 ? Buffer.alloc(0) : Buffer.concat([Buffer.from([0x0a, name.length]), name]);
  },
  responseDeserialize: (bytes) => {
    let status = 0;
    for (let i = 0; i + 1 < bytes.length; i += 2) if (bytes[i] === 0x08) status = bytes[i + 1];
    return { status };
  },
};
const HealthClient = grpc.makeGenericClientConstructor({ Check: healthCheck }, 'Health');

function servers() {
  const spec = process.env.VANTAGE_SERVERS ?? '';
  assert.ok(spec.length > 0, 'VANTAGE_SERVERS must name the servers to check');
  return spec.split(',').map((entry) => {
    const [name, address] = entry.split('=');
    assert.ok(expectedServices[name], `unknown server name ${name}`);
    return { name, address };
  });
}

function check(client, service) {
  return new Promise((resolve, reject) => {
    const deadline = new Date(Date.now() + 20000);  // generous: CI machines may be busy compiling
    client.Check(service, { deadline }, (error, response) => (error ? reject(error) : resolve(response)));
  });
}

for (const { name, address } of servers()) {
  test(`${name} at ${address} answers grpc.health.v1 Check with SERVING`, async () => {
    const client = new HealthClient(address, grpc.credentials.createInsecure());
    try {
      assert.equal((await check(client, '')).status, 1);
    } finally {
      client.close();
    }
  });

  test(`${name} at ${address} lists its services through reflection`, async () => {
    const reflection = new GrpcReflection(address, grpc.credentials.createInsecure(), {}, 'v1alpha');
    const services = await reflection.listServices();
    for (const service of expectedServices[name]) assert.ok(services.includes(service), `${service} not in ${services}`);
    const methods = await reflection.listMethods(expectedServices[name][0]);
    assert.ok(methods.length > 0, 'reflection returned no methods');
  });
}

test('an unknown health service name is NOT_FOUND, not SERVING', async () => {
  const { address } = servers()[0];
  const client = new HealthClient(address, grpc.credentials.createInsecure());
  try {
    await assert.rejects(check(client, 'no.such.Service'), (error) => error.code === grpc.status.NOT_FOUND);
  } finally {
    client.close();
  }
});
