// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/MirrorSymmetry.h"

#include "ompl_portfolio/eval/PortfolioEvaluation.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dMirror.h"
#include "ReportNumbers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ompl_portfolio
{
    using report::median;
    using report::fixed;
    namespace
    {
        double mean(const std::vector<double> &values)
        {
            double sum = 0.0;
            for (double v : values)
                sum += v;
            return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
        }
    } // namespace

    double MirrorSymmetry::choiceChangedFraction() const
    {
        return problems > 0 ? static_cast<double>(choiceChanged) / static_cast<double>(problems) : 0.0;
    }

    std::optional<MirrorSymmetry> mirrorSymmetry(const RuntimePredictor &predictor, const std::string &origin,
                                                 const RuntimeDataset &dataset,
                                                 const std::vector<std::size_t> &problems)
    {
        if (problems.empty())
            return std::nullopt;
        for (std::size_t i : problems)
            if (!asNav2d(*dataset.problems.at(i).problem))
                return std::nullopt;

        // The four images as datasets, so scoreWithPredictor maps the planners as for the tables.
        std::vector<MethodScores> images;
        images.push_back(scoreWithPredictor(predictor, origin, dataset, problems, 1));
        for (Mirror mirror : kMirrors)
        {
            RuntimeDataset image = dataset;
            for (std::size_t i : problems)
                image.problems[i].problem =
                    makeNav2dFamilyProblem(mirrored(*asNav2d(*dataset.problems[i].problem), mirror));
            images.push_back(scoreWithPredictor(predictor, origin, image, problems, 1));
        }

        MirrorSymmetry result;
        result.source = origin;
        result.predictsTime = predictor.predictsTime();
        result.problems = problems.size();
        const std::size_t planners = dataset.planners.size();
        std::vector<std::vector<double>> spreads(planners); // [planner][problem]
        std::vector<double> largest;
        for (std::size_t k = 0; k < problems.size(); ++k)
        {
            const std::size_t chosen = rankingOf(images.front().scores[k]).front();
            bool changed = false;
            for (std::size_t m = 1; m < images.size(); ++m)
                changed = changed || rankingOf(images[m].scores[k]).front() != chosen;
            result.choiceChanged += changed ? 1 : 0;
            double widest = 0.0;
            for (std::size_t p = 0; p < planners; ++p)
            {
                double lo = images.front().scores[k][p], hi = lo;
                for (const MethodScores &image : images)
                {
                    lo = std::min(lo, image.scores[k][p]);
                    hi = std::max(hi, image.scores[k][p]);
                }
                spreads[p].push_back(hi - lo);
                widest = std::max(widest, hi - lo);
            }
            largest.push_back(widest);
        }
        for (const std::vector<double> &s : spreads)
        {
            result.meanSpread.push_back(mean(s));
            result.medianSpread.push_back(median(s));
        }
        result.meanLargestSpread = mean(largest);
        result.medianLargestSpread = median(largest);
        return result;
    }

    std::vector<double> MirrorAveragedPredictor::predict(const Scene &scene) const
    {
        std::vector<double> sum = inner_.predict(scene);
        for (Mirror mirror : kMirrors)
        {
            const std::vector<double> image = inner_.predict(mirroredScene(scene, mirror));
            for (std::size_t p = 0; p < sum.size() && p < image.size(); ++p)
                sum[p] += image[p];
        }
        for (double &s : sum)
            s /= static_cast<double>(1 + kMirrors.size());
        return sum;
    }

    std::string mirrorSymmetryMarkdown(const std::vector<MirrorSymmetry> &rows,
                                       const std::vector<std::string> &planners)
    {
        if (rows.empty())
            return "";
        std::ostringstream md;
        md << "## Mirror symmetry (held-out split)\n\n";
        md << "Each held-out problem beside its three mirror images (about the workspace centre in x, in y, "
              "and both; start, goal and obstacles mirrored, headings with them). A mirror leaves the "
              "runtime distribution unchanged, so the four should get the same scores. Choice changed: "
              "the fraction of problems whose chosen planner (lowest score) differs between the problem "
              "and at least one image. Spread: per problem, the max - min of a planner's score over the "
              "four images (predicted log seconds for a regressor, -log P(fastest) for a classifier); "
              "mean / median over the problems, and of each problem's largest spread over the planners.\n\n";
        md << "| model | problems | choice changed | largest spread mean / median |";
        for (const std::string &p : planners)
            md << " " << p << " spread mean / median |";
        md << "\n|---|---:|---:|---|";
        for (std::size_t p = 0; p < planners.size(); ++p)
            md << "---|";
        md << "\n";
        for (const MirrorSymmetry &r : rows)
        {
            md << "| " << r.method << " | " << r.problems << " | " << fixed(r.choiceChangedFraction(), 3)
               << " (" << r.choiceChanged << ") | " << fixed(r.meanLargestSpread, 3) << " / "
               << fixed(r.medianLargestSpread, 3) << " |";
            for (std::size_t p = 0; p < r.meanSpread.size(); ++p)
                md << " " << fixed(r.meanSpread[p], 3) << " / " << fixed(r.medianSpread[p], 3) << " |";
            md << "\n";
        }
        return md.str();
    }
} // namespace ompl_portfolio
