#!/usr/bin/python3
"""Convert a TensorFlow.js graph model (model.json + .bin shards) into a frozen TensorFlow GraphDef (.pb) that
OpenCV 4.6's cv::dnn::readNetFromTensorflow loads.

OpenCV cannot read TF.js, and TensorFlow is not packaged in Debian, so this tool writes the GraphDef protobuf wire
format itself (a few message types, see `encode_*`) with numpy for the weights. What OpenCV 4.6 needs, measured on
the MobileNetV3-CenterNet of @vladmandic/human:
  * TF.js' fused ops (_FusedConv2D, FusedDepthwiseConv2dNative with fused_ops [BiasAdd, Relu, ...]) do not exist
    in OpenCV: each is split into Conv2D / DepthwiseConv2dNative + BiasAdd + the activation, the last node keeping
    the original name so consumers stay wired;
  * integer constants (resize sizes, reduction axes, concat axes) must be stored as int_val, not tensor_content;
  * the graph is cut at the requested outputs (--output), which drops TF.js' in-graph post-processing (TopKV2,
    GatherV2, FloorMod, ...) that OpenCV does not implement; the caller decodes the heads itself.
Float16-quantised weights (the package's "quantization": {"dtype": "float16"}) are widened to float32; uint8/uint16
affine quantisation is dequantised with its scale and min.

Usage: tfjs_to_frozen_pb.py MODEL.json OUT.pb --output NAME [--output NAME ...]
"""

import argparse
import base64
import json
import os
import struct
import sys

import numpy as np

# tensorflow/core/framework/types.proto
DTYPES = {"DT_FLOAT": 1, "DT_DOUBLE": 2, "DT_INT32": 3, "DT_UINT8": 4, "DT_INT16": 5, "DT_INT8": 6,
          "DT_STRING": 7, "DT_INT64": 9, "DT_BOOL": 10, "DT_HALF": 19}
NP_OF_MANIFEST = {"float32": np.float32, "int32": np.int32, "bool": np.bool_, "uint8": np.uint8}
# Activations that TF.js fuses into convolutions and that exist as standalone TF ops OpenCV imports.
FUSED_ACTIVATIONS = {"Relu", "Relu6", "Elu", "Sigmoid", "Tanh"}
# Attributes that only the fused ops carry.
FUSED_ONLY_ATTRS = {"fused_ops", "num_args", "epsilon", "leakyrelu_alpha"}


class ConversionError(Exception):
    pass


# ---- protobuf wire format -------------------------------------------------------------------------------------
def varint(n):
    if n < 0:
        n += 1 << 64  # int64 fields encode negatives as ten-byte two's complement
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def field_varint(num, value):
    return varint(num << 3) + varint(int(value))


def field_bytes(num, data):
    if isinstance(data, str):
        data = data.encode()
    return varint((num << 3) | 2) + varint(len(data)) + data


def field_float(num, value):
    return varint((num << 3) | 5) + struct.pack("<f", value)


def packed_varints(num, values):
    return field_bytes(num, b"".join(varint(int(v)) for v in values)) if values else b""


def encode_shape(dims, unknown_rank=False):
    # TensorShapeProto: dim = 2 (Dim: size = 1), unknown_rank = 3
    out = b"".join(field_bytes(2, field_varint(1, d)) for d in dims)
    if unknown_rank:
        out += field_varint(3, 1)
    return out


def encode_tensor(array, dtype_name):
    # TensorProto: dtype = 1, tensor_shape = 2, tensor_content = 4, float_val = 5, int_val = 7, bool_val = 11
    out = field_varint(1, DTYPES[dtype_name]) + field_bytes(2, encode_shape(array.shape))
    if dtype_name == "DT_INT32":
        # OpenCV's importer reads integer constants (sizes, axes) from int_val only.
        out += packed_varints(7, array.astype(np.int64).ravel().tolist())
    elif dtype_name == "DT_BOOL":
        out += packed_varints(11, array.astype(np.int64).ravel().tolist())
    elif dtype_name == "DT_FLOAT":
        out += field_bytes(4, np.ascontiguousarray(array, dtype="<f4").tobytes())
    else:
        raise ConversionError(f"constant of type {dtype_name} is not supported")
    return out


def encode_json_shape(shape):
    return encode_shape([int(d.get("size", -1)) for d in shape.get("dim", [])], shape.get("unknownRank", False))


def encode_attr(value):
    """AttrValue from its TF.js JSON form: list = 1, s = 2, i = 3, f = 4, b = 5, type = 6, shape = 7, tensor = 8."""
    if "list" in value:
        lst = value["list"]
        # ListValue: s = 2, i = 3 (packed), f = 4 (packed), b = 5 (packed), type = 6 (packed), shape = 7
        body = b"".join(field_bytes(2, base64.b64decode(s)) for s in lst.get("s", []))
        body += packed_varints(3, [int(i) for i in lst.get("i", [])])
        if lst.get("f"):
            body += field_bytes(4, b"".join(struct.pack("<f", float(f)) for f in lst["f"]))
        body += packed_varints(5, [1 if b else 0 for b in lst.get("b", [])])
        body += packed_varints(6, [DTYPES[t] for t in lst.get("type", [])])
        body += b"".join(field_bytes(7, encode_json_shape(s)) for s in lst.get("shape", []))
        return field_bytes(1, body)
    if "s" in value:
        return field_bytes(2, base64.b64decode(value["s"]))
    if "i" in value:
        return field_varint(3, int(value["i"]))
    if "f" in value:
        return field_float(4, float(value["f"]))
    if "b" in value:
        return field_varint(5, 1 if value["b"] else 0)
    if "type" in value:
        return field_varint(6, DTYPES[value["type"]])
    if "shape" in value:
        return field_bytes(7, encode_json_shape(value["shape"]))
    raise ConversionError(f"unsupported attribute value {value}")


def encode_node(name, op, inputs, attrs):
    """NodeDef: name = 1, op = 2, input = 3, attr = 5 (map<string, AttrValue>, entries key = 1, value = 2).
    attrs values are already-encoded AttrValue bytes."""
    out = field_bytes(1, name) + field_bytes(2, op)
    out += b"".join(field_bytes(3, i) for i in inputs)
    for key in sorted(attrs):
        out += field_bytes(5, field_bytes(1, key) + field_bytes(2, attrs[key]))
    return out


# ---- TF.js model reading ----------------------------------------------------------------------------------------
def read_weights(model_path, manifest):
    """Name -> numpy array for every weight in the manifest's shards."""
    base = os.path.dirname(model_path)
    weights = {}
    for group in manifest:
        blob = b""
        for shard in group["paths"]:
            shard_path = os.path.join(base, shard)
            try:
                with open(shard_path, "rb") as f:
                    blob += f.read()
            except OSError as e:
                raise ConversionError(f"{shard_path}: cannot read weight shard ({e.strerror})")
        offset = 0
        for w in group["weights"]:
            shape = [int(d) for d in w["shape"]]
            count = int(np.prod(shape)) if shape else 1
            quant = w.get("quantization")
            if quant and quant.get("dtype") == "float16":
                raw, nbytes = np.float16, 2
            elif quant and quant.get("dtype") in ("uint8", "uint16"):
                raw, nbytes = (np.uint8, 1) if quant["dtype"] == "uint8" else (np.uint16, 2)
            elif w["dtype"] in NP_OF_MANIFEST:
                raw = NP_OF_MANIFEST[w["dtype"]]
                nbytes = np.dtype(raw).itemsize
            else:
                raise ConversionError(f"{w['name']}: unsupported weight dtype {w['dtype']} / quantization {quant}")
            size = count * nbytes
            if offset + size > len(blob):
                raise ConversionError(f"{w['name']}: weight shards are truncated ({len(blob)} bytes, "
                                      f"need {offset + size})")
            values = np.frombuffer(blob, dtype=np.dtype(raw).newbyteorder("<"), count=count, offset=offset)
            if quant and quant.get("dtype") in ("uint8", "uint16"):
                values = values.astype(np.float32) * float(quant["scale"]) + float(quant["min"])
            if w["dtype"] == "float32":
                values = values.astype(np.float32)
            weights[w["name"]] = values.reshape(shape)
            offset += size
        if offset != len(blob):
            raise ConversionError(f"weight shards hold {len(blob)} bytes, the manifest describes {offset}")
    return weights


def input_name(ref):
    """'node:1' -> 'node', '^node' (control edge) -> 'node'."""
    return ref.lstrip("^").split(":")[0]


def reachable(nodes_by_name, outputs):
    keep, stack = set(), list(outputs)
    while stack:
        name = stack.pop()
        if name in keep:
            continue
        if name not in nodes_by_name:
            raise ConversionError(f"node '{name}' is referenced but not defined in the model")
        keep.add(name)
        stack.extend(input_name(i) for i in nodes_by_name[name].get("input", []))
    return keep


def split_fused(node):
    """A TF.js fused convolution -> [(name, op, inputs, json attrs)] of plain TF ops."""
    attrs = dict(node.get("attr", {}))
    fused = [base64.b64decode(s).decode() for s in attrs.get("fused_ops", {}).get("list", {}).get("s", [])]
    inputs = node["input"]
    base_op = "Conv2D" if node["op"] == "_FusedConv2D" else "DepthwiseConv2dNative"
    conv_attrs = {k: v for k, v in attrs.items() if k not in FUSED_ONLY_ATTRS}
    if not fused or fused[0] != "BiasAdd" or len(inputs) != 3:
        raise ConversionError(f"{node['name']}: fused ops {fused} with {len(inputs)} inputs are not supported "
                              "(expected BiasAdd [+ activation] with input, filter, bias)")
    activations = fused[1:]
    for a in activations:
        if a not in FUSED_ACTIVATIONS:
            raise ConversionError(f"{node['name']}: fused activation '{a}' is not supported")
    name = node["name"]
    conv_name = name + "/conv"
    bias_name = name + "/bias" if activations else name
    t_attr = {"T": attrs.get("T", {"type": "DT_FLOAT"})}
    out = [(conv_name, base_op, inputs[:2], conv_attrs),
           (bias_name, "BiasAdd", [conv_name, inputs[2]],
            {**t_attr, "data_format": attrs.get("data_format", {"s": base64.b64encode(b"NHWC").decode()})})]
    prev = bias_name
    for k, a in enumerate(activations):
        act_name = name if k == len(activations) - 1 else f"{name}/act{k}"
        out.append((act_name, a, [prev], t_attr))
        prev = act_name
    return out


def read_model(model_path):
    """The model.json of a TF.js graph model, as a dict."""
    try:
        with open(model_path) as f:
            model = json.load(f)
    except OSError as e:
        raise ConversionError(f"{model_path}: cannot read ({e.strerror})")
    except json.JSONDecodeError as e:
        raise ConversionError(f"{model_path}:{e.lineno}:{e.colno}: not valid JSON ({e.msg})")
    if model.get("format") != "graph-model" or "modelTopology" not in model:
        raise ConversionError(f"{model_path}: not a TF.js graph model (format '{model.get('format')}')")
    return model


def write_graph_def(graph, out_path):
    """Writes the encoded nodes as a GraphDef, atomically (a half-written model never replaces a good one)."""
    # GraphDef.versions = 4 (VersionDef producer = 1): OpenCV does not check it, TensorFlow tools want it.
    graph = bytes(graph) + field_bytes(4, field_varint(1, 1087))
    tmp = out_path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(graph)
    os.replace(tmp, out_path)


def report(prog, out_path, counts):
    summary = ", ".join(f"{n} {op}" for op, n in sorted(counts.items(), key=lambda kv: -kv[1]))
    print(f"{prog}: wrote {out_path} ({os.path.getsize(out_path)} bytes): {summary}")


def convert(model_path, out_path, outputs):
    model = read_model(model_path)
    nodes = model["modelTopology"]["node"]
    by_name = {n["name"]: n for n in nodes}
    keep = reachable(by_name, outputs)
    # OpenCV drops Identity nodes, so an Identity output would vanish from the net: give its name to its producer.
    renames = {}
    for out in outputs:
        node = by_name[out]
        if node["op"] == "Identity" and len(node.get("input", [])) == 1:
            renames[input_name(node["input"][0])] = out
            keep.discard(out)

    def rename(ref):
        name = input_name(ref)
        return ref.replace(name, renames[name], 1) if name in renames else ref

    weights = read_weights(model_path, model["weightsManifest"])

    graph = bytearray()
    counts = {}
    for node in nodes:  # the model's order is topological; keep it
        if node["name"] not in keep:
            continue
        node = {**node, "name": renames.get(node["name"], node["name"]),
                "input": [rename(i) for i in node.get("input", [])]}
        op = node["op"]
        if op == "Const":
            dtype = node["attr"]["dtype"]["type"]
            if node["name"] not in weights:
                raise ConversionError(f"constant '{node['name']}' has no weights in the manifest")
            value = weights[node["name"]]
            attrs = {"dtype": field_varint(6, DTYPES[dtype]), "value": field_bytes(8, encode_tensor(value, dtype))}
            graph += field_bytes(1, encode_node(node["name"], "Const", [], attrs))
            parts = [(node["name"], "Const")]
        elif op in ("_FusedConv2D", "FusedDepthwiseConv2dNative"):
            parts = split_fused(node)
            for name, part_op, inputs, attrs in parts:
                encoded = {k: encode_attr(v) for k, v in attrs.items() if not k.startswith("_")}
                graph += field_bytes(1, encode_node(name, part_op, inputs, encoded))
        else:
            encoded = {k: encode_attr(v) for k, v in node.get("attr", {}).items() if not k.startswith("_")}
            graph += field_bytes(1, encode_node(node["name"], op, node.get("input", []), encoded))
            parts = [(node["name"], op)]
        for p in parts:
            counts[p[1]] = counts.get(p[1], 0) + 1
    write_graph_def(graph, out_path)
    return counts


def make_parser(doc, output_help):
    """The command line both converters share: MODEL.json OUT.pb --output NAME..."""
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    parser.add_argument("model", help="TF.js model.json (its .bin shards beside it)")
    parser.add_argument("out", help="frozen GraphDef to write (.pb)")
    parser.add_argument("--output", action="append", required=True, help=output_help)
    return parser


def main():
    parser = make_parser(__doc__, "graph node to keep as an output (repeat); everything not feeding one is dropped")
    args = parser.parse_args()
    try:
        counts = convert(args.model, args.out, args.output)
    except ConversionError as e:
        print(f"tfjs_to_frozen_pb: error: {e}", file=sys.stderr)
        return 1
    report("tfjs_to_frozen_pb", args.out, counts)
    return 0


if __name__ == "__main__":
    sys.exit(main())
