#ifndef DYNDERIV_CLIENT_CASE_TABLES_H_
#define DYNDERIV_CLIENT_CASE_TABLES_H_

#include <ostream>

#include "dynderiv/v1/service.pb.h"

namespace dynderiv::client {

// The human forms of the service's messages.
void PrintCaseTable(const v1::ListCasesResponse& cases, std::ostream& out);
void PrintCase(const v1::Case& c, std::ostream& out);
void PrintDerivatives(const v1::GetDerivativesResponse& d, std::ostream& out);
void PrintQueryRows(const v1::QueryDerivativesResponse& rows,
                    std::ostream& out);

// "2026-12-14 18:00:00" (UTC) or "-" for an unset time.
std::string FormatTime(const google::protobuf::Timestamp& t);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_CASE_TABLES_H_
