// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// XGBoost C API helpers shared by the tree model's inference and its trainer (private to the
// libraries).

#include "ompl_portfolio/core/Error.h"

#include <xgboost/c_api.h>

#include <cmath>
#include <string>
#include <vector>

namespace ompl_portfolio::xgboost
{
    /// XGBoost's last error without the stack trace it appends on further lines.
    inline std::string lastError()
    {
        std::string message = XGBGetLastError();
        const auto end = message.find('\n');
        if (end != std::string::npos)
            message.erase(end);
        return message;
    }

    /// Throws Error with XGBoost's last message unless `rc` is 0.
    inline void check(int rc, const char *what)
    {
        if (rc != 0)
            throw Error(std::string("XGBoost ") + what + ": " + lastError());
    }

    /// A DMatrix that frees itself.
    struct Matrix
    {
        DMatrixHandle handle{nullptr};
        Matrix(const std::vector<float> &rows, std::size_t columns,
               const std::vector<float> *labels = nullptr)
        {
            check(XGDMatrixCreateFromMat(rows.data(), rows.size() / columns, columns, NAN, &handle),
                  "matrix");
            if (labels)
                check(XGDMatrixSetFloatInfo(handle, "label", labels->data(), labels->size()), "labels");
        }
        ~Matrix() { XGDMatrixFree(handle); }
        Matrix(const Matrix &) = delete;
        Matrix &operator=(const Matrix &) = delete;
    };
} // namespace ompl_portfolio::xgboost
