// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/Augmentation.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/train/FcTrainer.h"
#include "ompl_portfolio/nn/train/GnnTrainer.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/Nav2dMirror.h"

#include "support/Problems.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace ompl_portfolio;

namespace
{
    RuntimeDataset generatedDataset(int problems)
    {
        RuntimeDataset d;
        d.planners = {"Few", "Many"};
        d.timeoutSeconds = 1.0;
        d.fingerprint = "generated";
        const Nav2dGenerator generator;
        for (int i = 0; i < problems; ++i)
        {
            LabelledProblem lp;
            const Nav2dProblem problem = generator.generate(5, static_cast<std::uint64_t>(i));
            lp.problem = makeNav2dFamilyProblem(problem);
            const double n = static_cast<double>(problem.obstacles.size());
            lp.meanSeconds = {0.002 * n * n + 0.001 * i, 0.02};
            lp.solvedRuns = {10, 9};
            lp.runs = {10, 10};
            lp.firstHalfSeconds = {lp.meanSeconds[0], 0.01};
            lp.secondHalfSeconds = {lp.meanSeconds[0], 0.03};
            d.problems.push_back(lp);
        }
        return d;
    }
} // namespace

TEST(Augmentation, NamesRoundTripAndUnknownNamesAreErrors)
{
    EXPECT_EQ(augmentationFromString("none"), Augmentation::None);
    EXPECT_EQ(augmentationFromString("mirror"), Augmentation::Mirror);
    EXPECT_STREQ(toString(Augmentation::Mirror), "mirror");
    EXPECT_STREQ(toString(Augmentation::None), "none");
    for (Augmentation a : {Augmentation::Sensed, Augmentation::MirrorAndSensed})
        EXPECT_EQ(augmentationFromString(toString(a)), a);
    EXPECT_STREQ(toString(Augmentation::MirrorAndSensed), "mirror+sensed");
    try
    {
        augmentationFromString("rotate");
        FAIL() << "an unknown augmentation must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'rotate'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("mirror"), std::string::npos) << e.what();
    }
}

// A sensed copy sees the segmented obstacles and keeps the labels and the true planning problem.
TEST(Augmentation, SensedAddsEveryTrainingProblemAsTheCameraShowsIt)
{
    const RuntimeDataset d = generatedDataset(10);
    const DatasetSplit split = splitByProblem(d, 1);
    const AugmentedExamples e = augmentedExamples(d, split, Augmentation::MirrorAndSensed);
    ASSERT_EQ(e.split.train.size(), 5 * split.train.size()); // the original, 3 images, 1 sensed copy
    EXPECT_EQ(e.split.validation, split.validation);
    EXPECT_EQ(e.split.test, split.test);
    for (std::size_t k = 0; k < split.train.size(); ++k)
    {
        const LabelledProblem &original = d.problems[split.train[k]];
        const LabelledProblem &seen = e.dataset.problems[e.split.train[split.train.size() + 4 * k + 3]];
        EXPECT_EQ(seen.problem->id(), original.problem->id());
        EXPECT_EQ(seen.meanSeconds, original.meanSeconds);
        EXPECT_EQ(seen.problem->toJsonLine(), original.problem->toJsonLine());
        EXPECT_NE(sceneFingerprint(seen.problem->scene()), sceneFingerprint(original.problem->scene()));
        for (const WorkspaceObject &object : seen.problem->scene().objects)
            if (object.kind == ObjectKind::Obstacle)
                EXPECT_EQ(object.name.rfind("voxels/", 0), 0u) << object.name;
    }
}

TEST(Augmentation, NoneLeavesTheExamplesAsTheyAre)
{
    const RuntimeDataset d = generatedDataset(40);
    const DatasetSplit split = splitByProblem(d, 1);
    const AugmentedExamples e = augmentedExamples(d, split, Augmentation::None);
    EXPECT_EQ(e.dataset.problems.size(), d.problems.size());
    EXPECT_EQ(e.split.train, split.train);
    EXPECT_EQ(e.split.validation, split.validation);
    EXPECT_EQ(e.split.test, split.test);
}

TEST(Augmentation, MirrorAddsThreeImagesOfEveryTrainingProblemOnly)
{
    const RuntimeDataset d = generatedDataset(60);
    const DatasetSplit split = splitByProblem(d, 1);
    ASSERT_FALSE(split.validation.empty());
    ASSERT_FALSE(split.test.empty());
    const AugmentedExamples e = augmentedExamples(d, split, Augmentation::Mirror);

    // The training set grows 4x; validation and test are the same indices of the same problems.
    EXPECT_EQ(e.split.train.size(), 4 * split.train.size());
    EXPECT_EQ(e.dataset.problems.size(), d.problems.size() + 3 * split.train.size());
    EXPECT_EQ(e.split.validation, split.validation);
    EXPECT_EQ(e.split.test, split.test);
    for (std::size_t i = 0; i < d.problems.size(); ++i)
        EXPECT_EQ(e.dataset.problems[i].problem, d.problems[i].problem);
    EXPECT_EQ(e.dataset.fingerprint, d.fingerprint);
    EXPECT_EQ(e.dataset.planners, d.planners);

    // Every added example is a mirror image of a training problem, with that problem's labels.
    std::set<std::string> trainIds, heldOutIds;
    for (std::size_t i : split.train)
        trainIds.insert(d.problems[i].problem->id());
    for (std::size_t i : split.validation)
        heldOutIds.insert(d.problems[i].problem->id());
    for (std::size_t i : split.test)
        heldOutIds.insert(d.problems[i].problem->id());
    std::set<std::string> imageIds;
    for (std::size_t k = split.train.size(); k < e.split.train.size(); ++k)
    {
        const std::size_t index = e.split.train[k];
        ASSERT_GE(index, d.problems.size());
        const LabelledProblem &image = e.dataset.problems.at(index);
        const Nav2dProblem *nav2d = asNav2d(*image.problem);
        ASSERT_NE(nav2d, nullptr);
        imageIds.insert(nav2d->id);
        const std::size_t cut = nav2d->id.find("~mirror-");
        ASSERT_NE(cut, std::string::npos) << nav2d->id;
        const std::string originalId = nav2d->id.substr(0, cut);
        EXPECT_TRUE(trainIds.count(originalId)) << nav2d->id;
        EXPECT_FALSE(heldOutIds.count(originalId)) << nav2d->id;
        const auto original =
            std::find_if(d.problems.begin(), d.problems.end(),
                         [&](const LabelledProblem &lp) { return lp.problem->id() == originalId; });
        ASSERT_NE(original, d.problems.end());
        EXPECT_EQ(image.meanSeconds, original->meanSeconds);
        EXPECT_EQ(image.solvedRuns, original->solvedRuns);
        EXPECT_EQ(image.runs, original->runs);
        EXPECT_EQ(image.firstHalfSeconds, original->firstHalfSeconds);
        EXPECT_EQ(image.secondHalfSeconds, original->secondHalfSeconds);
        const Nav2dProblem &source = *asNav2d(*original->problem);
        // A real image, not a copy.
        EXPECT_TRUE(nav2d->start.x != source.start.x || nav2d->start.y != source.start.y ||
                    nav2d->start.theta != source.start.theta)
            << nav2d->id;
    }
    EXPECT_EQ(imageIds.size(), 3 * split.train.size()); // three distinct images each
}

TEST(Augmentation, MirrorOfAnotherFamilyIsAnErrorNamingTheProblem)
{
    RuntimeDataset d = generatedDataset(30);
    const DatasetSplit split = splitByProblem(d, 1);
    ASSERT_FALSE(split.train.empty());
    d.problems[split.train.back()].problem = std::make_shared<test::OtherFamilyProblem>("elsewhere");
    try
    {
        augmentedExamples(d, split, Augmentation::Mirror);
        FAIL() << "mirroring a problem of another family must throw";
    }
    catch (const Error &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("'elsewhere'"), std::string::npos) << what;
        EXPECT_NE(what.find("other-family"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    // No augmentation, no check: the families are the trainer's business.
    EXPECT_NO_THROW(augmentedExamples(d, split, Augmentation::None));
}

TEST(Augmentation, TrainersFitTheImagesAndRecordTheAugmentation)
{
    const RuntimeDataset d = generatedDataset(60);
    TrainOptions options;
    options.edgeConv = {{8}};
    options.head = {8};
    options.epochs = 2;
    options.patience = 2;
    const TrainResult plain = trainGnn(d, options);
    const auto plainRecord = nlohmann::json::parse(plain.model.trainingJson);
    EXPECT_FALSE(plainRecord.contains("augment"));
    EXPECT_FALSE(plainRecord.contains("augmented_train_examples"));

    options.augmentation = Augmentation::Mirror;
    const TrainResult mirrored = trainGnn(d, options);
    const auto record = nlohmann::json::parse(mirrored.model.trainingJson);
    EXPECT_EQ(record["augment"], "mirror");
    const std::size_t train = record["train_problems"].get<std::size_t>();
    EXPECT_EQ(train, plainRecord["train_problems"].get<std::size_t>());
    EXPECT_EQ(record["augmented_train_examples"].get<std::size_t>(), 4 * train);
    EXPECT_EQ(record["validation_problems"], plainRecord["validation_problems"]);
    EXPECT_EQ(record["problems"].get<std::size_t>(), d.problems.size());
    EXPECT_EQ(record["data_fingerprint"], "generated");
    // Four times the examples per epoch; the split reported is the problems' split.
    EXPECT_EQ(mirrored.split.train.size(), plain.split.train.size());
    EXPECT_EQ(mirrored.split.test, plain.split.test);
    const auto metrics = nlohmann::json::parse(mirrored.model.metricsJson);
    EXPECT_EQ(metrics["test_problems"].get<std::size_t>(), plain.split.test.size());

    FcTrainOptions fc;
    fc.grid.resolution = 4;
    fc.grid.samples = 1;
    fc.gridBranch = {4};
    fc.poseBranch = {4};
    fc.trunk = {4};
    fc.epochs = 1;
    fc.patience = 1;
    fc.augmentation = Augmentation::Mirror;
    const auto fcRecord = nlohmann::json::parse(trainFc(d, fc).model.trainingJson);
    EXPECT_EQ(fcRecord["augment"], "mirror");
    EXPECT_EQ(fcRecord["augmented_train_examples"].get<std::size_t>(),
              4 * fcRecord["train_problems"].get<std::size_t>());
}
