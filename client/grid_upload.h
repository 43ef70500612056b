#ifndef DYNDERIV_CLIENT_GRID_UPLOAD_H_
#define DYNDERIV_CLIENT_GRID_UPLOAD_H_

#include <grpcpp/grpcpp.h>

#include <map>
#include <ostream>
#include <string>

#include "client/server_connection.h"
#include "dynderiv/v1/service.pb.h"

namespace dynderiv::client {

// CGNS for a ".cgns" name or an HDF5 or ADF file (how CGNS is written);
// PLOT3D otherwise.
v1::GridFormat GuessGridFormat(const std::string& path);

// Sends the file at `path` with UploadGrid: its SHA-256 and size first
// (the file read once to hash it, then again to send it in 64 KiB chunks,
// so a file that changes in between is refused by the daemon's hash check).
// `grid` gets the stored grid. A file that cannot be read is NOT_FOUND
// before anything is sent.
grpc::Status UploadGridFile(ServerConnection& connection,
                            const std::string& path, v1::GridFormat format,
                            v1::Grid* grid);

// A case file's grid for the daemon: `grid_file` when given, else the file
// the spec names (grid.cgns_file or grid.plot3d_file, relative to
// `case_dir`), uploaded and named by grid.uploaded_grid instead; a spec
// with neither is left as it is. `uploaded` caches hashes by path, so a
// grid shared by many case files is sent once; `log` says what was sent.
grpc::Status UseUploadedGrid(ServerConnection& connection,
                             const std::string& grid_file,
                             const std::string& case_dir, v1::CaseSpec& spec,
                             std::map<std::string, v1::Grid>& uploaded,
                             std::ostream& log);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_GRID_UPLOAD_H_
