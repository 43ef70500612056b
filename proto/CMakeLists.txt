# dynderiv_proto: the messages (protobuf only, usable by the solver without
# gRPC). dynderiv_proto_grpc: the service stubs for the daemon and clients.
set(DYNDERIV_PROTOS
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/case.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/field_violation.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/wire_compat.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/service.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/worker.proto)
set(DYNDERIV_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${DYNDERIV_PROTO_OUT})

add_library(dynderiv_proto)
target_sources(dynderiv_proto PRIVATE ${DYNDERIV_PROTOS})
protobuf_generate(TARGET dynderiv_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${DYNDERIV_PROTO_OUT})
target_include_directories(dynderiv_proto PUBLIC ${DYNDERIV_PROTO_OUT})
target_link_libraries(dynderiv_proto PUBLIC protobuf::libprotobuf)

get_target_property(DYNDERIV_GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)
add_library(dynderiv_proto_grpc)
target_sources(dynderiv_proto_grpc PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/service.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/dynderiv/v1/worker.proto)
protobuf_generate(TARGET dynderiv_proto_grpc LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=${DYNDERIV_GRPC_CPP_PLUGIN}"
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${DYNDERIV_PROTO_OUT})
target_link_libraries(dynderiv_proto_grpc PUBLIC dynderiv_proto gRPC::grpc++)

# Python stubs for the script client (client/python), into the build tree.
find_program(DYNDERIV_GRPC_PYTHON_PLUGIN grpc_python_plugin REQUIRED)
set(DYNDERIV_PY_OUT ${CMAKE_BINARY_DIR}/python)
set(DYNDERIV_PY_STUBS
  ${DYNDERIV_PY_OUT}/dynderiv/v1/case_pb2.py
  ${DYNDERIV_PY_OUT}/dynderiv/v1/field_violation_pb2.py
  ${DYNDERIV_PY_OUT}/dynderiv/v1/wire_compat_pb2.py
  ${DYNDERIV_PY_OUT}/dynderiv/v1/service_pb2.py
  ${DYNDERIV_PY_OUT}/dynderiv/v1/service_pb2_grpc.py
  ${DYNDERIV_PY_OUT}/dynderiv/v1/worker_pb2.py
  ${DYNDERIV_PY_OUT}/dynderiv/v1/worker_pb2_grpc.py)
add_custom_command(
  OUTPUT ${DYNDERIV_PY_STUBS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DYNDERIV_PY_OUT}/dynderiv/v1
  COMMAND ${CMAKE_COMMAND} -E touch ${DYNDERIV_PY_OUT}/dynderiv/__init__.py
          ${DYNDERIV_PY_OUT}/dynderiv/v1/__init__.py
  COMMAND protobuf::protoc -I ${CMAKE_CURRENT_SOURCE_DIR}
          --python_out=${DYNDERIV_PY_OUT}
          --grpc_python_out=${DYNDERIV_PY_OUT}
          --plugin=protoc-gen-grpc_python=${DYNDERIV_GRPC_PYTHON_PLUGIN}
          ${DYNDERIV_PROTOS}
  DEPENDS ${DYNDERIV_PROTOS}
  COMMENT "Generating Python stubs for dynderiv.v1")
add_custom_target(dynderiv_python_stubs ALL DEPENDS ${DYNDERIV_PY_STUBS})
