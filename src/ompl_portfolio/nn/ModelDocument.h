// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Hash.h"

#include <nlohmann/json.hpp>

#include <string>

namespace ompl_portfolio
{
    /// Checksum of a model document without its "fnv1a64" field (compact dump): any change to a
    /// value, not only to the weights, is detected, so a damaged file never loads as a wrong model.
    inline std::string modelDocumentChecksum(nlohmann::ordered_json document)
    {
        document.erase("fnv1a64");
        return toHex(fnv1a64(document.dump()));
    }
} // namespace ompl_portfolio
